"""The simulated vehicle's GNSS receiver: a u-blox ZED-F9P, at its datasheet accuracy (paper Sec. III-B,
Table 2).

The paper records a ZED-F9P fix at 4 Hz; its latitude and longitude are the ``ublox_latitude`` and
``ublox_longitude`` of the data set's meta files, from which the route points are placed in the ego frame
(Eq. 10-12). [GnssReceiver][ipclab.route.gnss.GnssReceiver] turns the true east/north position into such a
fix ([GnssFix][ipclab.route.gnss.GnssFix]): a time-correlated (first-order Gauss-Markov) error plus white
jitter, sized by the correction mode ([GnssMode][ipclab.route.gnss.GnssMode], ``GNSS_MODES``: standalone,
SBAS, RTK), rounded to the receiver's 1e-7 deg resolution.

[ipclab.sim.sensors.SensorSuite][] runs it with the vehicle's other sensors; the heading stage reads
its fixes for the GNSS course ([ipclab.heading.course][]).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

# ZED-F9P horizontal accuracy (u-blox ZED-F9P data sheet, UBX-17051259): 1.5 m CEP standalone, 1.0 m CEP
# with SBAS (in Japan: MSAS/QZSS), 0.01 m + 1 ppm CEP with RTK. For a circular Gaussian error of
# standard deviation sigma per axis, CEP = sigma sqrt(2 ln 2) = 1.1774 sigma.
CEP_TO_SIGMA = 1.0 / math.sqrt(2.0 * math.log(2.0))  # [-]
GNSS_DECIMALS = 7  # latitude/longitude resolution of UBX-NAV-PVT: 1e-7 deg (about 1.1 cm)


@dataclass(frozen=True)
class GnssMode:
    """Error model of one GNSS correction mode.

    The horizontal error is the sum of a slowly wandering part (atmosphere, orbits, multipath; first-order
    Gauss-Markov with correlation time ``tau``) and white jitter between fixes. ``cep`` is the datasheet
    figure; ``white_fraction`` of its variance is white, the rest correlated.

    Attributes
    ----------
    name : str
        Fix type written to the meta files (``ublox_fix_type``).
    cep : float
        Circular error probable of the horizontal position [m].
    tau : float
        Correlation time of the wandering error [s].
    white_fraction : float
        Share of the error variance that is white from fix to fix [-].
    """

    name: str
    cep: float
    tau: float
    white_fraction: float

    @property
    def sigma(self) -> float:
        """Standard deviation of the total error per axis (east, north) [m]."""
        return self.cep * CEP_TO_SIGMA


GNSS_MODES = {
    # tau: standalone and SBAS errors wander over minutes (ionosphere, orbit/clock corrections); RTK
    # residuals are multipath, decorrelating in tens of seconds. Chosen from typical receiver behaviour.
    "standalone": GnssMode("3d", cep=1.5, tau=120.0, white_fraction=0.05),
    "sbas": GnssMode("3d_sbas", cep=1.0, tau=120.0, white_fraction=0.05),
    "rtk": GnssMode("rtk_fixed", cep=0.011, tau=20.0, white_fraction=0.3),  # 0.01 m + 1 ppm at 1 km
}
DEFAULT_GNSS_MODE = "sbas"  # the paper mentions no RTK base station, so no RTK corrections are assumed


@dataclass(frozen=True)
class GnssFix:
    """One GNSS fix.

    Attributes
    ----------
    latitude, longitude : float
        Reported position [deg], rounded to ``GNSS_DECIMALS`` decimals.
    error : ndarray, shape (2,)
        The error that was added, east and north [m] (known only in simulation).
    fix_type : str
        The mode's name (``"3d_sbas"``, ``"rtk_fixed"``, ...).
    h_acc : float
        The receiver's 1-sigma horizontal accuracy estimate [m] (UBX-NAV-PVT ``hAcc``).
    """

    latitude: float
    longitude: float
    error: np.ndarray
    fix_type: str
    h_acc: float


class GnssReceiver:
    """A ZED-F9P: true east/north position in, noisy latitude/longitude out.

    The wandering error follows e_{k+1} = phi e_k + sqrt(1 - phi^2) sigma_c w_k with phi = exp(-dt / tau),
    which keeps its standard deviation at sigma_c for any update rate; it starts from that stationary
    distribution, so the first fix is as wrong as any other.

    Parameters
    ----------
    to_gnss : callable (x, y) -> (lat, lon)
        The world's east/north [m] to latitude/longitude [deg] conversion
        ([World.to_gnss][ipclab.sim.world.World.to_gnss]).
    rng : numpy.random.Generator
    mode : str
        A key of ``GNSS_MODES``.
    """

    def __init__(self, to_gnss, rng: np.random.Generator, mode: str = DEFAULT_GNSS_MODE) -> None:
        if mode not in GNSS_MODES:
            raise ValueError(f"GNSS mode must be one of {sorted(GNSS_MODES)}, got {mode!r}")
        self.mode = GNSS_MODES[mode]
        self._to_gnss = to_gnss
        self._rng = rng
        self._sigma_c = self.mode.sigma * math.sqrt(1.0 - self.mode.white_fraction)
        self._sigma_w = self.mode.sigma * math.sqrt(self.mode.white_fraction)
        self.bias = rng.normal(0.0, self._sigma_c, 2)  # [m] east, north: the wandering part now

    def read(self, x: float, y: float, dt: float) -> GnssFix:
        """Advance the error by ``dt`` [s] and return the fix for the true position (x, y) [m]."""
        if not (math.isfinite(x) and math.isfinite(y) and math.isfinite(dt) and dt >= 0):
            raise ValueError(f"GNSS read needs finite x, y and dt >= 0, got {x}, {y}, {dt}")
        phi = math.exp(-dt / self.mode.tau)
        self.bias = phi * self.bias + math.sqrt(1.0 - phi * phi) * self._rng.normal(0.0, self._sigma_c, 2)
        error = self.bias + self._rng.normal(0.0, self._sigma_w, 2)
        lat, lon = self._to_gnss(x + error[0], y + error[1])
        lat, lon = round(float(lat), GNSS_DECIMALS), round(float(lon), GNSS_DECIMALS)
        return GnssFix(lat, lon, error, self.mode.name, self.mode.sigma)
