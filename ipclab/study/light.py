"""How much the time of day moves a driver's waypoints, at the same poses and the same traffic.

The paper's claim (Tables 3 and 5) is that camera fusion degrades at night while LiDAR segmentation does not.
[light_shift][ipclab.study.light.light_shift] isolates the light from everything else: the expert drives a
route once at noon; at every ``every``-th frame the simulator stops and the same moment is sensed under each
condition (the camera rendered by [Camera][ipclab.sim.camera.Camera], the LiDAR scanned again with that
condition's sun noise). Each network predicts its waypoints from each condition's sensing, with the same route
points and wheel speeds, and the shift is how far they move from noon's:

    shift(c) = mean over frames and waypoints of || w_i(c) - w_i(noon) ||_2   [m]

Nothing else differs between the conditions, so a shift is the network's sensitivity to the light alone. The
relative shift divides it by the mean distance of noon's waypoints from the vehicle, so that drivers with
different horizons compare (TransFuser predicts 4 waypoints, 1-4 s ahead; DeepIPCv2 3). How far a camera
baseline leans on its camera at all is measured the same way: its shift when noon's frame is replaced by a
black one (``blind``), the limit of a night without light. For a
TransFuser the camera-to-LiDAR attention share of each fusion stage is kept too (the mean, over the camera's
32 anchor tokens, of the attention weight the last block of each fusion transformer gives the 32 LiDAR
tokens; 0.5 for uniform attention).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from ipclab.baselines.driver import BaselineDriver
from ipclab.baselines.transfuser import TransFuser
from ipclab.deepipcv2.policy import DeepIPCv2Driver
from ipclab.route.route_points import RouteTracker
from ipclab.sim.camera import Camera
from ipclab.sim.camera_light import LIGHT_CONDITIONS
from ipclab.sim.camera_light import luma as image_luma

if TYPE_CHECKING:
    from ipclab.sim.env import CampusEnv
    from ipclab.sim.roads import Route

LIDAR_TOKENS = slice(32, 64)  # a fusion transformer's tokens: 0-31 the camera's anchors, 32-63 the LiDAR's


@dataclass
class LightShift:
    """What [light_shift][ipclab.study.light.light_shift] measured.

    Attributes
    ----------
    frames : int
        Moments sensed (each under every condition).
    shift : dict
        Driver name -> condition -> mean waypoint shift from noon's prediction [m] (noon: 0).
    relative : dict
        Driver name -> condition -> ``shift`` over the mean distance of noon's waypoints from the vehicle.
    blind : dict
        Camera driver name -> its relative shift from noon when the camera frame is black (LiDAR as at noon).
    attention : dict
        Condition -> camera-to-LiDAR attention share per fusion stage, for a TransFuser (else empty).
    luminance : dict
        Condition -> mean luma of the rendered images (0-255, ITU-R BT.601 weights).
    waypoints : dict
        Driver name -> condition -> predicted waypoints, shape (frames, n, 2) [m] (ego frame).
    """

    frames: int
    shift: dict[str, dict[str, float]]
    relative: dict[str, dict[str, float]]
    blind: dict[str, float]
    attention: dict[str, list[float]]
    luminance: dict[str, float]
    waypoints: dict[str, dict[str, np.ndarray]] = field(repr=False)

    def markdown(self) -> str:
        """One row per driver: its waypoint shift from noon per condition, in centimetres and relative."""
        lines = ["| driver | " + " | ".join(f"{c} [cm] (relative)" for c in LIGHT_CONDITIONS)
                 + " | camera black |",
                 "|---|" + "---|" * (len(LIGHT_CONDITIONS) + 1)]
        for name, by_condition in self.shift.items():
            rel = self.relative[name]
            cells = " | ".join(f"{100 * by_condition[c]:.1f} ({rel[c]:.1%})" for c in LIGHT_CONDITIONS)
            blind = f"({self.blind[name]:.1%})" if name in self.blind else "–"
            lines.append(f"| {name} | {cells} | {blind} |")
        return "\n".join(lines)


def light_shift(drivers: dict[str, BaselineDriver | DeepIPCv2Driver], route: Route, world: str = "test",
                traffic_seed: int = 0, frames: int = 80, every: int = 4, camera: Camera | None = None,
                env: CampusEnv | None = None) -> LightShift:
    """Waypoint shift from noon of each driver when only the light changes (module docstring).

    Parameters
    ----------
    drivers : dict
        Name -> a [BaselineDriver][ipclab.baselines.driver.BaselineDriver] or a
        [DeepIPCv2Driver][ipclab.deepipcv2.policy.DeepIPCv2Driver] (its network is called directly: no PID, no
        route state is changed).
    route : ipclab.sim.roads.Route
        A route of ``env``'s world.
    world : str
        The [CampusEnv][ipclab.sim.env.CampusEnv] area the route belongs to (``"train_val"`` or ``"test"``);
        ignored when ``env`` is given.
    traffic_seed : int
        Seed of the drive's traffic and sensor noise.
    frames : int
        Frames the expert drives (0.25 s each).
    every : int
        Sense every ``every``-th frame, from frame ``every`` on.
    camera : Camera, optional
        The camera (``Camera(seed=0)`` when None).
    env : CampusEnv, optional
        An environment to drive in (a new ``CampusEnv(world, world_seed=0)`` when None).

    Returns
    -------
    LightShift

    Raises
    ------
    ValueError
        No driver, or ``frames`` / ``every`` below 1.
    """
    from ipclab.online.drivers import ExpertDriver
    from ipclab.sim.env import CampusEnv

    if not drivers:
        raise ValueError("drivers must name at least one BaselineDriver or DeepIPCv2Driver")
    if frames < 1 or every < 1:
        raise ValueError(f"frames and every must be >= 1, got {frames} and {every}")
    env = env if env is not None else CampusEnv(world, world_seed=0)
    camera = camera if camera is not None else Camera(seed=0)
    obs = env.reset(route, "noon", seed=traffic_seed)
    lat, lon = route.gnss()
    expert, tracker = ExpertDriver(), RouteTracker(lat, lon)
    expert.start_route(lat, lon, env, seed=traffic_seed)
    predicted = {name: {c: [] for c in LIGHT_CONDITIONS} for name in drivers}
    dark = {name: [] for name, driver in drivers.items() if isinstance(driver, BaselineDriver)}
    attention = {c: [] for c in LIGHT_CONDITIONS}
    luma = {c: [] for c in LIGHT_CONDITIONS}
    for frame in range(1, frames + 1):
        action = expert.act(obs)
        obs = env.step(action.steering, action.throttle)
        rp1, rp2 = tracker.update(obs.latitude, obs.longitude, obs.heading)
        if frame % every:
            continue
        pose = (env.state.x, env.state.y, env.state.heading)
        for c in LIGHT_CONDITIONS:
            image = camera.render(env.world, pose, env.traffic, c, obs.frame)
            scan = env.lidar.scan(env.world, pose, env.traffic, frame=obs.frame, condition=c)
            luma[c].append(float(image_luma(image).mean()))
            for name, driver in drivers.items():
                wp, shares = _predict(driver, image, scan, rp1, rp2, obs.wheel_speeds)
                predicted[name][c].append(wp)
                if shares is not None:
                    attention[c].append(shares)
                if c == "noon" and name in dark:
                    black = np.zeros_like(image)
                    dark[name].append(_predict(driver, black, scan, rp1, rp2, obs.wheel_speeds)[0])
    waypoints = {n: {c: np.stack(v) for c, v in by.items()} for n, by in predicted.items()}
    shift = {n: {c: float(np.linalg.norm(by[c] - by["noon"], axis=-1).mean()) for c in LIGHT_CONDITIONS}
             for n, by in waypoints.items()}
    reach = {n: float(np.linalg.norm(by["noon"], axis=-1).mean()) for n, by in waypoints.items()}
    relative = {n: {c: v / reach[n] for c, v in by.items()} for n, by in shift.items()}
    blind = {n: float(np.linalg.norm(np.stack(v) - waypoints[n]["noon"], axis=-1).mean()) / reach[n]
             for n, v in dark.items()}
    shares = {c: [float(s) for s in np.mean(v, axis=0)] for c, v in attention.items() if v}
    luminance = {c: float(np.mean(v)) for c, v in luma.items()}
    return LightShift(len(luma["noon"]), shift, relative, blind, shares, luminance, waypoints)


def _predict(driver: BaselineDriver | DeepIPCv2Driver, image: np.ndarray, scan, rp1: np.ndarray,
             rp2: np.ndarray, wheel_speeds: np.ndarray) -> tuple[np.ndarray, list[float] | None]:
    """One network call: (waypoints (n, 2), camera-to-LiDAR shares per stage or None)."""
    if isinstance(driver, DeepIPCv2Driver):
        return driver.predict(scan.points[:, :3], scan.classes, rp1, rp2, wheel_speeds), None
    if not isinstance(driver, BaselineDriver):
        raise TypeError(f"a driver must be a BaselineDriver or DeepIPCv2Driver, got {type(driver).__name__}")
    if not isinstance(driver.model, TransFuser):
        return driver.predict(image, scan.points[:, :3], rp1, rp2, wheel_speeds), None
    driver.model.keep_attention()
    try:
        waypoints = driver.predict(image, scan.points[:, :3], rp1, rp2, wheel_speeds)
        shares = [float(blocks[-1][0].mean(0)[:32, LIDAR_TOKENS].sum(-1).mean())
                  for blocks in driver.model.attention_maps()]
    finally:
        driver.model.keep_attention(False)
    return waypoints, shares
