"""Light and sensor of the simulated front camera ([ipclab.sim.camera][]): noon, evening and night.

Shading works in linear light on the materials' sRGB colours ([Material][ipclab.sim.geometry.Material],
decoded with gamma 2.2): a surface's radiance is its albedo times the irradiance it receives,

    E = sky (1 + n_z) / 2  +  sun max(0, n . l) lit  +  sum over lamps k of lamp max(0, n . l_k) / (d_k^2 + 1)
        +  headlight spot(angle) max(0, n . l_h) / (d_h^2 + 0.5),

Lambert's law for the sun (direction l, colour and strength per condition), a sky dome for the ambient term
and point lights falling off with the square of the distance. ``lit`` comes from shadow rays toward the sun
from the sunward pixels ([sun_visibility][ipclab.sim.camera_light.sun_visibility]): the world is made of
vertical prisms, so the ray's horizontal path is a 2-D ray (the LiDAR's footprint test) along which its
height rises by tan(sun elevation); foliage and mesh let part of the light through. Shadows are cast at half
resolution (``SHADOW_BLOCK``): one ray per 2 x 2 block of pixels on the same surface, its own ray for a pixel
whose block's first pixel lies on another, so a shadow's edge on the ground moves in steps of 2 px and an
object's outline stays sharp. Distance fades everything toward the horizon sky (aerial perspective).

Conditions (``LIGHTING``): noon has a high sun (60 deg) and a blue sky; evening a low warm sun (7 deg, from
the west-north-west) whose shadows run ten times the height of what casts them, and an orange horizon; night
has no sun, a faint sky glow, the street lamps (the campus's light poles, 4 m and taller, ``LAMP_MIN_HEIGHT``)
as warm point lights whose heads glow, and the WHILL's own light as a cone from its front. Lamps cast no
shadows.

The sensor ([sensor_image][ipclab.sim.camera_light.sensor_image]): a fixed exposure per condition (a camera
at night opens up and raises its gain, and cannot make up all of the missing light), optical blur (Gaussian,
wider at night), shot and read noise amplified by the gain, a black level that lifts the darkest pixels,
gamma 2.2 and 8-bit quantisation. The noise is the standard normal deviates it is given (the camera takes
them from a bank, [Camera.noise][ipclab.sim.camera.Camera.noise]).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from ipclab.sim.geometry import (
    CYLINDER,
    MATERIAL_COLOR,
    MATERIAL_INDEX,
    MATERIAL_POROSITY,
    Primitives,
    expand_runs,
)
from ipclab.sim.lidar import ray_footprint

GAMMA = 2.2  # sRGB approximated by a pure power law
ALBEDO = (MATERIAL_COLOR / 255.0) ** GAMMA  # (M, 3) linear albedo per material
ALBEDO32 = ALBEDO.astype(np.float32)
LAMP_MIN_HEIGHT = 3.5  # [m] metal poles at least this tall carry a lamp (street and parking lights)
LAMP_RANGE = 70.0  # [m] lamps farther from the camera are left out
LAMP_COUNT = 12  # the nearest this many lamps light the scene
LAMP_GLOW = 0.4  # [m] the top of a lamp pole that glows at night
HEADLIGHT = (0.75, 0.6)  # [m] the WHILL's light: ahead of the pose point (its front edge), above the ground
SHADOW_BIAS = 0.02  # [m] a shadow ray starts this far from its surface
SUN_GLOW = 0.25  # [-] sky radiance toward the sun, per unit of the sun's irradiance
SHADOW_BIN = 0.5  # [m] width of the sun-aligned strips that pair points with the prisms that may shade them
SHADOW_RANGE = 150.0  # [m] farther points are not tested for shadow (the fog hides them)
SHADOW_BLOCK = 2  # [px] shadow rays are cast once per SHADOW_BLOCK x SHADOW_BLOCK block of one surface
HEADLIGHT_AXIS = np.array([0.0, np.cos(np.radians(5.0)), -np.sin(np.radians(5.0))], np.float32)  # 5 deg down
SPOT_COS = (np.cos(np.radians(15.0)), np.cos(np.radians(35.0)))  # full light inside 15 deg, none beyond 35


@dataclass(frozen=True)
class Lighting:
    """Illumination and sensor settings of one condition (linear RGB, relative units).

    Attributes
    ----------
    sun_elevation_deg, sun_bearing_deg : the sun's elevation and compass bearing (clockwise from north); no
        sun when ``sun`` is zero.
    sun : (3,) irradiance of the sun on a surface facing it.
    sky : (3,) ambient irradiance from the sky dome on an upward surface.
    horizon, zenith : (3,) sky radiance at the horizon and overhead.
    lamp : (3,) intensity of a street lamp (irradiance at 1 m); zero where the lamps are off.
    headlight : (3,) intensity of the vehicle's light on its axis (irradiance at 1 m).
    fog : distance at which the scene has faded 63 % toward the horizon sky [m].
    exposure : linear gain from radiance to the sensor's 0..1 range.
    gain : analogue gain of the sensor (multiplies its noise).
    blur_px : sigma of the optical blur [px].
    black : black level added to the linear signal (0..1).
    """

    sun_elevation_deg: float
    sun_bearing_deg: float
    sun: tuple[float, float, float]
    sky: tuple[float, float, float]
    horizon: tuple[float, float, float]
    zenith: tuple[float, float, float]
    lamp: tuple[float, float, float] = (0.0, 0.0, 0.0)
    headlight: tuple[float, float, float] = (0.0, 0.0, 0.0)
    fog: float = 600.0
    exposure: float = 0.35
    gain: float = 1.0
    blur_px: float = 0.5
    black: float = 0.0

    def sun_direction(self) -> np.ndarray:
        """(3,) unit vector toward the sun, world frame (east, north, up)."""
        e, b = np.radians(self.sun_elevation_deg), np.radians(self.sun_bearing_deg)
        return np.array([np.sin(b) * np.cos(e), np.cos(b) * np.cos(e), np.sin(e)])


LIGHTING: dict[str, Lighting] = {
    "noon": Lighting(60.0, 200.0, sun=(3.0, 2.94, 2.85), sky=(0.50, 0.60, 0.80), horizon=(1.9, 2.1, 2.4),
                     zenith=(0.8, 1.3, 2.3)),
    "evening": Lighting(9.0, 292.0, sun=(3.2, 2.0, 1.05), sky=(0.10, 0.10, 0.14), horizon=(1.1, 0.62, 0.36),
                        zenith=(0.14, 0.17, 0.32), fog=400.0, exposure=0.8, gain=2.0, blur_px=0.6,
                        black=0.002),
    "night": Lighting(-30.0, 0.0, sun=(0.0, 0.0, 0.0), sky=(0.0015, 0.0017, 0.0024),
                      horizon=(0.006, 0.0055, 0.0065), zenith=(0.001, 0.0012, 0.002), lamp=(20.0, 15.5, 10.0),
                      headlight=(5.0, 5.0, 4.6), fog=250.0, exposure=2.0, gain=8.0, blur_px=1.0, black=0.003),
}
LIGHT_CONDITIONS = tuple(LIGHTING)
LUMA = np.array([0.299, 0.587, 0.114])  # ITU-R BT.601 weights of R', G', B' in luma
SHOT_NOISE = 4e-4  # [-] variance of the shot noise per unit signal at gain 1
READ_NOISE = 1e-3  # [-] sigma of the read noise at gain 1


def shade(hits, world, condition: str, camera_xy, right, fwd, mount_height: float, mount_forward: float,
          rays: np.ndarray, sky: np.ndarray | None = None) -> np.ndarray:
    """Linear radiance (H, W, 3), float32, of a cast image ([CameraHits][ipclab.sim.camera.CameraHits]).

    ``camera_xy``, ``right`` and ``fwd`` are the camera's world position and axes (2-D unit vectors);
    ``rays`` (H, W, 3) the unit ray of each pixel in the camera frame, for the sky; ``sky`` the
    condition's [sky_gradient][ipclab.sim.camera_light.sky_gradient] of ``rays`` if the caller keeps it.
    """
    light = LIGHTING[condition]
    h, w = hits.depth.shape
    depth = hits.depth.reshape(-1)
    solid = np.flatnonzero(np.isfinite(depth))  # flat pixel indices: a take is cheaper than a mask
    n = hits.normal.reshape(-1, 3).take(solid, axis=0).astype(np.float32, copy=False)
    p64 = hits.point.reshape(-1, 3).take(solid, axis=0)
    p = p64.astype(np.float32)
    mat, prim, depth = hits.material.reshape(-1)[solid], hits.prim.reshape(-1)[solid], depth[solid]
    irr = _rgb(light.sky) * (0.5 + 0.5 * n[:, 2:])
    l_cam = np.zeros(3, np.float32)
    if max(light.sun) > 0:
        s = light.sun_direction()
        l_cam = np.array([s[0] * right[0] + s[1] * right[1], s[0] * fwd[0] + s[1] * fwd[1], s[2]], np.float32)
        cos = n @ l_cam
        test = np.flatnonzero((cos > 0) & (depth <= SHADOW_RANGE))
        ray, leader = _shadow_rays(solid[test], prim[test], h, w)
        lit = np.zeros(len(n), np.float32)
        vis = np.empty(len(test))
        vis[ray] = sun_visibility(p64[test[ray]], prim[test[ray]], hits.prims, l_cam, mount_height)
        lit[test] = vis[leader]
        irr += _rgb(light.sun) * (np.maximum(cos, 0.0) * lit)[:, None]
    emit = None
    if max(light.lamp) > 0:
        lamps = _lamps(world, camera_xy, right, fwd, mount_height).astype(np.float32)
        if len(lamps):
            irr += _rgb(light.lamp) * _point_lights(p, n, lamps, 1.0)[:, None]
            z1 = hits.prims.z1[np.maximum(prim, 0)]
            glow = ((prim >= 0) & (mat == MATERIAL_INDEX["metal-pole"]) & (z1 >= LAMP_MIN_HEIGHT)
                    & (p[:, 2] + mount_height > z1 - LAMP_GLOW))
            emit = np.where(glow[:, None], 2.0 * _rgb(light.lamp), np.float32(0.0))
    if max(light.headlight) > 0:
        src = np.array([[0.0, HEADLIGHT[0] - mount_forward, HEADLIGHT[1] - mount_height]], np.float32)
        d = p - src
        dist = np.sqrt(np.einsum("nc,nc->n", d, d))
        cos_axis = (d @ HEADLIGHT_AXIS) / np.maximum(dist, 1e-6)
        spot = np.clip((cos_axis - SPOT_COS[1]) / (SPOT_COS[0] - SPOT_COS[1]), 0.0, 1.0)
        irr += _rgb(light.headlight) * (spot * _point_lights(p, n, src, 0.5))[:, None]
    colour = ALBEDO32[mat] * irr
    if emit is not None:
        colour += emit
    horizon = _rgb(light.horizon)
    out = (sky_gradient(condition, rays) if sky is None else sky).reshape(-1, 3).copy()
    if max(light.sun) > 0:  # the sky glows around a low sun (the surfaces written below cover it)
        glow = np.maximum(rays.reshape(-1, 3) @ l_cam, np.float32(0.0))
        for _ in range(4):  # cos^16, by squaring
            glow *= glow
        out += (np.float32(SUN_GLOW) * _rgb(light.sun)) * glow[:, None]
    fade = np.exp(-depth / light.fog).astype(np.float32)[:, None]
    colour *= fade
    colour += horizon * (1.0 - fade)
    out[solid] = colour
    return out.reshape(h, w, 3)


def sky_gradient(condition: str, rays: np.ndarray) -> np.ndarray:
    """Radiance (H, W, 3), float32, of the sky without the sun's glow: from the horizon colour to the
    zenith's with the square root of each unit ray's (``rays``, (H, W, 3)) elevation sine."""
    light = LIGHTING[condition]
    horizon, zenith = _rgb(light.horizon), _rgb(light.zenith)
    return horizon + (zenith - horizon) * np.sqrt(np.clip(rays[..., 2:], 0.0, 1.0)).astype(np.float32)


def luma(image: np.ndarray) -> np.ndarray:
    """Luma of an RGB image (H, W, 3) -> (H, W), float64, in the image's units (0-255 for uint8): the
    ITU-R BT.601 weighting ``LUMA`` of its gamma-encoded channels."""
    image = np.asarray(image)
    if image.ndim != 3 or image.shape[2] != 3:
        raise ValueError(f"image must have shape (H, W, 3) (RGB), got {image.shape}")
    return image @ LUMA


def _rgb(c) -> np.ndarray:
    return np.asarray(c, dtype=np.float32)


def _point_lights(p: np.ndarray, n: np.ndarray, lights: np.ndarray, soft: float) -> np.ndarray:
    """Summed Lambert irradiance (N,) on points ``p`` (N, 3) with normals ``n`` from unit point lights at
    ``lights`` (K, 3): cos(incidence) / (d^2 + soft) each (``soft`` [m^2] keeps a near light finite)."""
    total = np.zeros(len(p), np.float32)
    for lx, ly, lz in lights:
        dx, dy, dz = lx - p[:, 0], ly - p[:, 1], lz - p[:, 2]
        d2 = dx * dx + dy * dy + dz * dz
        cos = np.maximum(dx * n[:, 0] + dy * n[:, 1] + dz * n[:, 2], 0.0) / np.sqrt(d2 + 1e-12)
        total += cos / (d2 + soft)
    return total


def sun_visibility(points: np.ndarray, own: np.ndarray, prims: Primitives, sun: np.ndarray,
                   mount_height: float) -> np.ndarray:
    """Share of the sun each point sees (0 in full shadow, 1 lit): a shadow ray per point.

    Parameters
    ----------
    points : (N, 3) camera-frame points [m] (z relative to the camera, ``mount_height`` above the ground).
    own : (N,) index into ``prims`` of each point's own prism (-1: ground); a convex prism never shades
        its own sunward faces, so it is skipped.
    prims : Primitives in the camera frame's axes.
    sun : (3,) unit vector toward the sun in the camera frame (elevation > 0).

    Returns
    -------
    ndarray, shape (N,), in [0, 1].
    """
    n_pts = len(points)
    out = np.ones(n_pts)
    horiz = float(np.hypot(sun[0], sun[1]))
    if n_pts == 0 or len(prims) == 0 or sun[2] <= 0:
        return out
    ex, ey, cot = sun[0] / horiz, sun[1] / horiz, horiz / sun[2]
    px, py, ph = points[:, 0], points[:, 1], points[:, 2] + mount_height
    # sun-aligned strips: a toward the sun, b across; points sorted by (strip, a)
    a, b = px * ex + py * ey, py * ex - px * ey
    strip = np.floor(b / SHADOW_BIN).astype(np.int64)
    s0 = strip.min()
    span = 8.0 * (np.abs(a).max() + prims.radius.max() + prims.z1.max() * cot + 1.0)
    key = (strip - s0) * span + a + 0.5 * span
    order = np.argsort(key)  # ties may fall in any order: which prisms shade a point does not depend on it
    key = key[order]
    pa, pb, radius = prims.cx * ex + prims.cy * ey, prims.cy * ex - prims.cx * ey, prims.radius
    b_lo = np.floor((pb - radius) / SHADOW_BIN).astype(np.int64)
    n_strip = np.floor((pb + radius) / SHADOW_BIN).astype(np.int64) - b_lo + 1
    jp, k = expand_runs(n_strip)  # (prism, strip) candidates
    js = b_lo[jp] + k - s0
    first = np.searchsorted(key, js * span + (pa - radius - prims.z1 * cot)[jp] + 0.5 * span, "left")
    last = np.searchsorted(key, js * span + (pa + radius)[jp] + 0.5 * span, "right")
    count = np.maximum(last - first, 0)
    run, k = expand_runs(count)  # (prism, point) candidates: the points of each strip's key range
    jj, ii = jp[run], order[first[run] + k]
    keep = jj != own[ii]
    jj, ii = jj[keep], ii[keep]
    shadow = np.zeros(n_pts)
    cyl = prims.kind[jj] == CYLINDER
    for shape in (True, False):  # one footprint test per shape: most candidates are trees' cylinders
        j, i = jj[cyl == shape], ii[cyl == shape]
        d_in, d_out, _ = ray_footprint(ex, ey, prims.cx[j] - px[i], prims.cy[j] - py[i], prims.ux[j],
                                        prims.uy[j], prims.hl[j], prims.hw[j], shape, cos=False)
        lo = np.maximum(np.maximum(d_in, SHADOW_BIAS), (prims.z0[j] - ph[i]) * cot)
        hit = lo <= np.minimum(d_out, (prims.z1[j] - ph[i]) * cot)
        np.maximum.at(shadow, i[hit], 1.0 - MATERIAL_POROSITY[prims.material[j[hit]]])
    return out - shadow


def _shadow_rays(pixels: np.ndarray, prim: np.ndarray, h: int, w: int) -> tuple[np.ndarray, np.ndarray]:
    """Which of the sunward pixels cast a shadow ray (``SHADOW_BLOCK``), and whose ray each one takes.

    ``pixels`` (N,) are flat indices into the (``h``, ``w``) image, ``prim`` (N,) their surfaces' prisms
    (-1: ground). Returns the indices into ``pixels`` of the pixels that cast a ray, and (N,) for every
    pixel the index of the pixel whose ray it takes: its block's first pixel where that one is sunward and on
    the same surface, itself otherwise.
    """
    first = _block_first(h, w)[pixels]
    where = np.full(h * w, -1)
    where[pixels] = np.arange(len(pixels))
    leader = where[first]
    own = (leader < 0) | (prim[np.maximum(leader, 0)] != prim)
    leader[own] = np.flatnonzero(own)
    return np.flatnonzero(leader == np.arange(len(pixels))), leader


@functools.lru_cache(maxsize=8)
def _block_first(h: int, w: int) -> np.ndarray:
    """(h * w,) flat index of the first pixel of each pixel's ``SHADOW_BLOCK`` block (read-only)."""
    rows, cols = np.divmod(np.arange(h * w), w)
    first = (rows - rows % SHADOW_BLOCK) * w + cols - cols % SHADOW_BLOCK
    first.flags.writeable = False
    return first


def _lamps(world, camera_xy, right, fwd, mount_height: float) -> np.ndarray:
    """(K, 3) camera-frame positions of the lamps (tops of tall metal poles) within ``LAMP_RANGE``."""
    prims = world.static_primitives
    tall = ((prims.kind == CYLINDER) & (prims.material == MATERIAL_INDEX["metal-pole"])
            & (prims.z1 >= LAMP_MIN_HEIGHT))
    dx, dy = prims.cx[tall] - camera_xy[0], prims.cy[tall] - camera_xy[1]
    near = np.hypot(dx, dy) <= LAMP_RANGE
    dx, dy, z = dx[near], dy[near], prims.z1[tall][near]
    order = np.argsort(np.hypot(dx, dy), kind="stable")[:LAMP_COUNT]
    dx, dy, z = dx[order], dy[order], z[order]
    return np.stack([dx * right[0] + dy * right[1], dx * fwd[0] + dy * fwd[1], z + 0.1 - mount_height],
                    axis=1)


def sensor_image(radiance: np.ndarray, condition: str, noise: np.ndarray) -> np.ndarray:
    """The 8-bit RGB image (H, W, 3) a camera makes of linear ``radiance`` (H, W, 3) under ``condition``:
    exposure, blur, shot and read noise times the gain, black level, gamma 2.2, rounding.

    ``noise`` (H, W, 3) holds standard normal deviates, one per pixel and channel, scaled here by the
    signal's shot noise and the read noise.
    """
    light = LIGHTING[condition]
    if np.shape(noise) != np.shape(radiance):
        raise ValueError(f"noise must have the radiance's shape {np.shape(radiance)}, got {np.shape(noise)}")
    x = _blur(np.asarray(radiance, np.float32) * np.float32(light.exposure), light.blur_px)
    np.clip(x, 0.0, 4.0, out=x)
    sigma = np.sqrt(np.float32(SHOT_NOISE * light.gain) * x) + np.float32(READ_NOISE * light.gain)
    x += np.float32(light.black) + sigma * noise
    np.clip(x, 0.0, 1.0, out=x)
    return _ENCODE[(x * np.float32(len(_ENCODE) - 1) + np.float32(0.5)).astype(np.intp)]


_ENCODE = np.round(255.0 * np.linspace(0.0, 1.0, 1 << 16) ** (1.0 / GAMMA)).astype(np.uint8)  # gamma LUT


def _blur(img: np.ndarray, sigma: float) -> np.ndarray:
    """Separable Gaussian blur of (H, W, C) by ``sigma`` px, edges repeated."""
    if sigma <= 0:
        return img
    r = max(int(np.ceil(2.5 * sigma)), 1)
    k = np.exp(-0.5 * (np.arange(-r, r + 1) / sigma) ** 2).astype(np.float32)
    k /= k.sum()
    for axis in (0, 1):
        n = img.shape[axis]
        p = np.pad(img, [(r, r) if a == axis else (0, 0) for a in range(img.ndim)], mode="edge")
        p = np.moveaxis(p, axis, 0)
        acc = k[0] * p[:n]
        for i in range(1, 2 * r + 1):
            acc += k[i] * p[i:i + n]
        img = np.moveaxis(acc, 0, axis)
    return img
