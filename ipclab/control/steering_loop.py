"""The steering loop of Algorithm 1's PID branch: identified, analysed and tuned (paper Algorithm 1, Sec.
III-A; [Conventions: control][conventions-control]).

Algorithm 1's lateral PID steers towards the aim point (wp1 + wp2) / 2 of the predicted waypoints. The loop
it closes is small enough to write down and to take apart with the tools of notebook 04:

- **The plant.** Steering commands a yaw rate through the motors' lag, ``K / (tau s + 1)``; the heading
  integrates it, and the aim-point angle adds the lateral offset seen ``L`` metres ahead
  ([ipclab.control.vehicle.heading_plant][]), sampled at 4 Hz with the command held for a period, plus
  ``delay_frames`` whole periods between a measurement and the command it produces (0 in the simulator,
  where the network answers before the next frame; one on a robot whose network needs most of a period).
  [identify_steering_plant][ipclab.control.steering_loop.identify_steering_plant] recovers ``K``, ``tau`` and
  the delay from what a drive logs (the applied steering and the wheel speeds) by least squares.
- **The margins.** [steering_report][ipclab.control.steering_loop.steering_report] closes the loop with a
  controller and reports its margins ([ipclab.control.transfer.closed_loop_report][]) and its dominant
  closed-loop mode: the lightly damped pole pair is the weave a loop shows when anything disturbs it.
- **The weave as a limit cycle.** A loop that is unstable in the small is held by the steering's limit of
  +-1. The describing function of that saturation
  ([saturation_gain][ipclab.control.steering_loop.saturation_gain]) predicts the oscillation's frequency
  (where the loop's phase is -180 deg) and amplitude (where the saturation's equivalent gain brings the loop
  gain to one): [predict_limit_cycle][ipclab.control.steering_loop.predict_limit_cycle]. Measured weaves come
  from [measure_weave][ipclab.control.steering_loop.measure_weave] (the spectral peak of a logged signal).
- **Gains with margins.** [design_steering_pd][ipclab.control.steering_loop.design_steering_pd] chooses a PD
  with a filtered derivative on the aim-point error in radians, the fastest whose loop keeps a stated phase
  and gain margin on the sampled plant (a type-2 plant needs no integral to hold a straight line).

References: K. J. Astrom and R. M. Murray, *Feedback Systems* (2nd ed., 2021), ch. 10 and 11 (loop shaping,
margins); J.-J. E. Slotine and W. Li, *Applied Nonlinear Control* (1991), ch. 5 (describing functions).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from ipclab.control.pid import PIDGains
from ipclab.control.vehicle import CRUISE_SPEED, DT, heading_plant
from ipclab.control.whill import WHILL_C2, WhillC2

if TYPE_CHECKING:  # python-control loads inside the functions that build loops
    import control as ct

    from ipclab.control.transfer import ClosedLoopReport

MAX_DELAY_FRAMES = 3  # the largest delay identify_steering_plant tries [frames]
WEAVE_BAND = (0.1, 1.0)  # frequencies a weave of the WHILL can have [Hz]: 10 s to 1 s periods, below Nyquist
DESIGN_PHASE_MARGIN = 50.0  # [deg] the textbook target for a well-damped loop (about 0.5 damping)
DESIGN_GAIN_MARGIN = 2.5  # [-] the loop gain may grow 2.5x (a slower motor, a longer look-ahead) stably
DESIGN_DERIVATIVE_FILTER = 0.25  # [s] Tf of the derivative's first-order filter: one control period
# [1/rad] the most steering per radian of aim-point error alternating frame to frame (the gain at Nyquist):
# the bundled network's predicted aim angle jumps by 0.02 rad (std) from frame to frame on closed-loop drives,
# so 3 per rad keeps that noise to a few hundredths of steering, the size of its MLP's own error
DESIGN_NOISE_GAIN = 3.0


@dataclass(frozen=True)
class SteeringPlant:
    """The lateral plant Algorithm 1's steering PID drives, as numbers.

    Attributes
    ----------
    yaw_gain : float
        K, the yaw rate a steering of 1 settles at [rad/s].
    time_constant : float
        tau, the motors' first-order lag [s].
    delay_frames : int
        Whole control periods from the vehicle's deviation to the steering it produces acting [-]: a
        robot's computing latency, or the predicted waypoints' own lag behind the deviation
        ([identify_waypoint_response][ipclab.control.steering_loop.identify_waypoint_response]).
    waypoint_gain : float
        How much of the true aim-point angle the predicted waypoints show [-]: 1 for perfect waypoints.
    dt : float
        Control period [s].
    """

    yaw_gain: float = WHILL_C2.max_yaw_rate
    time_constant: float = WHILL_C2.motor_time_constant
    delay_frames: int = 0
    waypoint_gain: float = 1.0
    dt: float = DT

    def __post_init__(self) -> None:
        if not (math.isfinite(self.yaw_gain) and self.yaw_gain > 0):
            raise ValueError(f"yaw_gain must be a finite number > 0 [rad/s], got {self.yaw_gain!r}")
        if not (math.isfinite(self.time_constant) and self.time_constant > 0):
            raise ValueError(f"time_constant must be a finite number > 0 [s], got {self.time_constant!r}")
        if int(self.delay_frames) != self.delay_frames or self.delay_frames < 0:
            raise ValueError(f"delay_frames must be an integer >= 0, got {self.delay_frames!r}")
        if not (math.isfinite(self.dt) and self.dt > 0):
            raise ValueError(f"dt must be a finite number > 0 [s], got {self.dt!r}")
        if not (math.isfinite(self.waypoint_gain) and self.waypoint_gain > 0):
            raise ValueError(f"waypoint_gain must be a finite number > 0, got {self.waypoint_gain!r}")

    @property
    def params(self) -> WhillC2:
        """The WHILL's numbers with this plant's yaw gain and lag."""
        return replace(WHILL_C2, max_yaw_rate=self.yaw_gain, motor_time_constant=self.time_constant)

    def aim_tf(self, speed: float = CRUISE_SPEED, lookahead: float | None = None) -> ct.TransferFunction:
        """The sampled loop plant: steering [-] -> aim-point angle error [rad] at ``speed`` [m/s].

        The exact zero-order-hold discretisation of K (s + v / L) / (s^2 (tau s + 1))
        ([ipclab.control.vehicle.heading_plant][] with ``output="aim"``), times z^-d for the delay and the
        waypoint gain; ``lookahead`` L [m] defaults to 1.5 s at ``speed`` (the aim point's distance,
        Algorithm 1).
        """
        import control as ct

        plant = heading_plant(self.params, speed, self.dt, "aim", lookahead, discrete=True)
        if self.delay_frames:
            plant = plant * ct.tf([1], [1] + [0] * self.delay_frames, self.dt)
        return plant * self.waypoint_gain


@dataclass(frozen=True)
class DesignChoice:
    """The plant and targets a steering design is made for (what ``"tuned"`` gains are).

    Attributes
    ----------
    delay_frames, waypoint_gain : int, float
        The loop's lag [frames] and the waypoints' gain [-]
        ([SteeringPlant][ipclab.control.steering_loop.SteeringPlant]).
    phase_margin, gain_margin, noise_gain : float
        [deg], [-], [1/rad] ([design_steering_pd][ipclab.control.steering_loop.design_steering_pd]).
    """

    delay_frames: int = 0
    waypoint_gain: float = 1.0
    phase_margin: float = DESIGN_PHASE_MARGIN
    gain_margin: float = DESIGN_GAIN_MARGIN
    noise_gain: float = DESIGN_NOISE_GAIN

    def __post_init__(self) -> None:
        SteeringPlant(delay_frames=self.delay_frames, waypoint_gain=self.waypoint_gain)  # checks both
        if not (self.phase_margin > 0 and self.gain_margin > 1 and self.noise_gain > 0):
            raise ValueError(f"need phase_margin > 0 [deg], gain_margin > 1 and noise_gain > 0 [1/rad], got "
                             f"{self.phase_margin!r}, {self.gain_margin!r}, {self.noise_gain!r}")

    @property
    def name(self) -> str:
        """The gains option that names this design, e.g. ``design:delay=1,gain=0.5,pm=50,gm=2.5,noise=5``
        ([ipclab.control.gains.controllers][] reads it back)."""
        return (f"{DESIGN_PREFIX}delay={self.delay_frames},gain={self.waypoint_gain:g},"
                f"pm={self.phase_margin:g},gm={self.gain_margin:g},noise={self.noise_gain:g}")

    @classmethod
    def parse(cls, name: str) -> DesignChoice:
        """The design a [name][ipclab.control.steering_loop.DesignChoice.name] gives."""
        match = _DESIGN_NAME.fullmatch(name)
        if not match:
            raise ValueError(f"a design is named {DESIGN_PREFIX}delay=D,gain=G,pm=P,gm=M,noise=N, got "
                             f"{name!r}")
        d, g, pm, gm, noise = match.groups()
        return cls(int(d), float(g), float(pm), float(gm), float(noise))


DESIGN_PREFIX = "design:"  # a gains option naming a steering design (DesignChoice.name)
_NUMBER = r"([0-9]+(?:\.[0-9]*)?(?:e-?[0-9]+)?)"
_DESIGN_NAME = re.compile(DESIGN_PREFIX + r"delay=([0-9]+),gain=" + _NUMBER + r",pm=" + _NUMBER + r",gm="
                          + _NUMBER + r",noise=" + _NUMBER)


# The design of ipclab's "tuned" gains (ipclab.control.gains.tuned_steering): the candidate chosen on
# the bundled seg_both's online-validation drives (ipclab.study.steering, results/steering/selection.json).
# The PD designed on the nominal plant (perfect waypoints, no lag) drove best there, by a hair over the one
# designed on the identified plant with noise gain 5 (8.16 against 8.17 interventions per km: 24
# interventions in 18 drives each)
TUNED_DESIGN = DesignChoice(delay_frames=0, waypoint_gain=1.0, phase_margin=50.0, gain_margin=2.5,
                            noise_gain=3.0)


@dataclass(frozen=True)
class WaypointResponse:
    """How predicted waypoints follow the true deviation:
    [identify_waypoint_response][ipclab.control.steering_loop.identify_waypoint_response].

    Attributes
    ----------
    gain : float
        g of predicted_k = g ideal_{k - lag} + bias [-].
    lag : int
        [frames].
    bias : float
        [rad], positive = the prediction aims further left.
    residual : float
        RMS of what the fit leaves [rad]: the prediction's noise, as the PID's derivative sees it.
    correlation : float
        Between predicted_k and ideal_{k - lag} [-].
    samples : int
    """

    gain: float
    lag: int
    bias: float
    residual: float
    correlation: float
    samples: int


def identify_waypoint_response(predicted: np.ndarray, ideal: np.ndarray, max_lag: int = MAX_DELAY_FRAMES,
                               mask: np.ndarray | None = None) -> WaypointResponse:
    """Least-squares fit of the predicted aim-point angle to the ideal one, a few frames earlier.

    ``ideal`` is the angle to the aim point of perfect waypoints (the lane centre 1 and 2 s ahead, as
    [ipclab.control.tracking.route_waypoints][] places them) at the pose the vehicle had; ``predicted`` the
    same angle from the network's waypoints at that frame. For each lag 0 .. ``max_lag`` the model
    predicted_k = g ideal_{k - lag} + bias is fitted where ``mask`` holds at both frames; the lag with the
    smallest residual is kept. A gain below 1 means the waypoints show only part of a deviation to the PID
    branch, a lag means they show it late: both belong to the plant it drives.

    Parameters
    ----------
    predicted, ideal : ndarray, shape (T,)
        Aim-point angle errors [rad] (theta - 90 deg, positive = aim to the left).
    max_lag : int
        [frames].
    mask : ndarray of bool, shape (T,), optional
        Usable frames (the driver drove, moving); all by default.

    Returns
    -------
    WaypointResponse
    """
    p = np.asarray(predicted, dtype=np.float64)
    q = np.asarray(ideal, dtype=np.float64)
    if p.ndim != 1 or p.shape != q.shape:
        raise ValueError(f"predicted and ideal must be 1-D of the same length, got {p.shape} and {q.shape}")
    ok = np.ones(p.shape, bool) if mask is None else np.asarray(mask, bool)
    if ok.shape != p.shape:
        raise ValueError(f"mask must have shape {p.shape}, got {ok.shape}")
    ok = ok & np.isfinite(p) & np.isfinite(q)
    if int(max_lag) != max_lag or max_lag < 0:
        raise ValueError(f"max_lag must be an integer >= 0, got {max_lag!r}")
    best = None
    for lag in range(int(max_lag) + 1):
        k = np.arange(lag, len(p))
        k = k[ok[k] & ok[k - lag]]
        if len(k) < 10 or np.ptp(q[k - lag]) == 0:
            raise ValueError(f"need at least 10 usable frames with a varying ideal angle, got {len(k)} "
                             f"(lag {lag})")
        design = np.stack([q[k - lag], np.ones(len(k))], axis=1)
        (g, bias), *_ = np.linalg.lstsq(design, p[k], rcond=None)
        residual = float(np.sqrt(np.mean((p[k] - design @ np.array([g, bias])) ** 2)))
        if best is None or residual < best.residual:
            best = WaypointResponse(float(g), lag, float(bias), residual,
                                    float(np.corrcoef(p[k], q[k - lag])[0, 1]), len(k))
    return best


@dataclass(frozen=True)
class Identification:
    """What [identify_steering_plant][ipclab.control.steering_loop.identify_steering_plant] found.

    Attributes
    ----------
    plant : SteeringPlant
        The best-fitting plant.
    pole : float
        a of omega_{k+1} = a omega_k + b u_{k-d}, exp(-dt / tau) [-].
    input_gain : float
        b, K (1 - a) [rad/s].
    rms_residual : dict
        Root-mean-square one-step error of the yaw rate [rad/s] for each delay tried.
    samples : int
        Frames the fit used.
    """

    plant: SteeringPlant
    pole: float
    input_gain: float
    rms_residual: dict
    samples: int


def identify_steering_plant(steering: np.ndarray, yaw_rate: np.ndarray, dt: float = DT,
                            max_delay: int = MAX_DELAY_FRAMES, mask: np.ndarray | None = None
                            ) -> Identification:
    """Least-squares identification of the steering -> yaw-rate lag from a logged drive.

    Over one held period the motors' lag K / (tau s + 1) gives exactly
    omega_{k+1} = a omega_k + b u_{k-d} with a = exp(-dt / tau) and b = K (1 - a). Each delay d = 0 ..
    ``max_delay`` is fitted by least squares over the frames where ``mask`` holds; the one with the smallest
    residual is kept.

    Parameters
    ----------
    steering : ndarray, shape (T,)
        The steering applied after each frame [-] (``ipclab.online.drive.DriveLog.steering``).
    yaw_rate : ndarray, shape (T,)
        The yaw rate at each frame [rad/s] ([yaw_rates][ipclab.control.steering_loop.yaw_rates] of the logged
        wheel speeds).
    dt : float
        Control period [s].
    max_delay : int
        Largest delay tried [frames].
    mask : ndarray of bool, shape (T,), optional
        Frames k whose step k -> k + 1 may be used (e.g. moving, no contact); all by default.

    Returns
    -------
    Identification

    Raises
    ------
    ValueError
        Shapes differ, values are not finite, or fewer than 10 usable steps, or no excitation.
    """
    u = np.asarray(steering, dtype=np.float64)
    w = np.asarray(yaw_rate, dtype=np.float64)
    if u.ndim != 1 or u.shape != w.shape:
        raise ValueError(f"steering and yaw_rate must be 1-D of the same length, got {u.shape} and {w.shape}")
    if not (np.isfinite(u).all() and np.isfinite(w).all()):
        raise ValueError("steering and yaw_rate must be finite (got NaN or inf)")
    if int(max_delay) != max_delay or max_delay < 0:
        raise ValueError(f"max_delay must be an integer >= 0, got {max_delay!r}")
    ok = np.ones(u.shape, bool) if mask is None else np.asarray(mask, bool)
    if ok.shape != u.shape:
        raise ValueError(f"mask must have shape {u.shape}, got {ok.shape}")
    best, residuals = None, {}
    for d in range(int(max_delay) + 1):
        k = np.arange(d, len(u) - 1)
        k = k[ok[k]]
        if len(k) < 10:
            raise ValueError(f"need at least 10 usable steps to identify the plant, got {len(k)} (delay {d})")
        regressors = np.stack([w[k], u[k - d]], axis=1)
        if np.linalg.matrix_rank(regressors) < 2:
            raise ValueError("the logged steering does not excite the yaw rate (constant or proportional)")
        (a, b), *_ = np.linalg.lstsq(regressors, w[k + 1], rcond=None)
        rms = float(np.sqrt(np.mean((regressors @ np.array([a, b]) - w[k + 1]) ** 2)))
        residuals[d] = rms
        if best is None or rms < best[0] and 0 < a < 1:
            best = (rms, float(a), float(b), d, len(k))
    _, a, b, d, n = best
    if not 0 < a < 1:
        raise ValueError(f"the fitted pole {a:.4g} is not a stable first-order lag (0 < a < 1)")
    plant = SteeringPlant(yaw_gain=b / (1.0 - a), time_constant=-dt / math.log(a), delay_frames=d, dt=dt)
    return Identification(plant, a, b, residuals, n)


def yaw_rates(wheels: np.ndarray, params: WhillC2 = WHILL_C2) -> np.ndarray:
    """Yaw rate r (w_r - w_l) / b [rad/s] of logged wheel speeds, shape (T, 2) [rad/s] -> (T,)."""
    wheels = np.asarray(wheels, dtype=np.float64)
    if wheels.ndim != 2 or wheels.shape[1] != 2:
        raise ValueError(f"wheels must have shape (T, 2) [w_l, w_r], got {wheels.shape}")
    return params.wheel_radius * (wheels[:, 1] - wheels[:, 0]) / params.track_width


@dataclass(frozen=True)
class Mode:
    """A closed-loop pole pair as an oscillation.

    Attributes
    ----------
    frequency : float
        Damped frequency [Hz] (0 for a real pole).
    damping : float
        Damping ratio zeta of the equivalent continuous pole ln(z) / dt [-]; below 0 grows.
    pole : complex
        The z-plane pole.
    """

    frequency: float
    damping: float
    pole: complex

    @property
    def period(self) -> float:
        """1 / frequency [s] (inf for a real pole)."""
        return 1.0 / self.frequency if self.frequency > 0 else math.inf


def dominant_mode(closed_loop: ct.LTI) -> Mode:
    """The least damped oscillating pole pair of a sampled closed loop (or its slowest real pole).

    Parameters
    ----------
    closed_loop : ct.LTI
        A discrete-time system.

    Returns
    -------
    Mode
    """
    if not closed_loop.isdtime(strict=True):
        raise ValueError("dominant_mode needs a discrete-time system")
    dt = closed_loop.dt
    modes = []
    for z in np.atleast_1d(closed_loop.poles()):
        if abs(z) < 1e-12:
            continue  # a pure delay's pole at the origin has no continuous counterpart
        s = np.log(complex(z)) / dt
        modes.append(Mode(abs(s.imag) / (2 * math.pi), -s.real / abs(s) if abs(s) > 0 else 1.0, complex(z)))
    oscillating = [m for m in modes if m.frequency > 1e-9]
    pool = oscillating or modes
    return min(pool, key=lambda m: m.damping if m.frequency > 1e-9 else -abs(m.pole))


@dataclass(frozen=True)
class SteeringReport:
    """One controller on one steering plant.

    Attributes
    ----------
    report : ClosedLoopReport
        Step response and margins ([ipclab.control.transfer.closed_loop_report][]).
    mode : Mode
        The dominant closed-loop mode: the weave a disturbance excites.
    crossover : float
        Gain-crossover frequency of the loop [Hz] (NaN if the gain never crosses 1).
    """

    report: ClosedLoopReport
    mode: Mode
    crossover: float


def steering_report(controller: ct.LTI, plant: ct.LTI) -> SteeringReport:
    """Close the steering loop and report margins, crossover and dominant mode.

    Parameters
    ----------
    controller : ct.LTI
        The discrete controller on the aim-point error [rad] (e.g.
        [ipclab.control.transfer.window_pid_tf][] of the paper's gains with their error scale).
    plant : ct.LTI
        [SteeringPlant.aim_tf][ipclab.control.steering_loop.SteeringPlant.aim_tf].
    """
    import control as ct

    from ipclab.control.transfer import closed_loop_report

    loop = controller * plant
    gm, pm, sm, wpc, wgc, wms = ct.stability_margins(loop)
    return SteeringReport(closed_loop_report(plant, controller), dominant_mode(ct.feedback(loop, 1)),
                          float(wgc) / (2 * math.pi) if np.isfinite(wgc) and wgc > 0 else math.nan)


def saturation_gain(amplitude: float, limit: float = 1.0) -> float:
    """Describing function N(A) of a saturation at +-``limit`` for a sinusoid of ``amplitude`` (real, [-]).

    N(A) = 1 for A <= limit, else (2 / pi) (asin(r) + r sqrt(1 - r^2)) with r = limit / A
    (Slotine and Li, Sec. 5.2): the saturation's equivalent gain falls from 1 towards 0 as the sinusoid grows.
    """
    if not (amplitude >= 0 and limit > 0):
        raise ValueError(f"need amplitude >= 0 and limit > 0, got {amplitude!r}, {limit!r}")
    if amplitude <= limit:
        return 1.0
    r = limit / amplitude
    return 2.0 / math.pi * (math.asin(r) + r * math.sqrt(1.0 - r * r))


@dataclass(frozen=True)
class LimitCycle:
    """A predicted self-sustained oscillation of a loop with a saturated input.

    Attributes
    ----------
    frequency : float
        [Hz], where the loop's phase is -180 deg.
    loop_gain : float
        |C P| there [-] (> 1: unstable in the small).
    amplitude : float
        Amplitude of the sinusoid entering the saturation (the unclipped steering) [-].
    output_amplitude : float
        Amplitude of the plant's output (the aim-point angle error) [rad]: the saturation's first harmonic
        N(A) A times |P| at the frequency.
    """

    frequency: float
    loop_gain: float
    amplitude: float
    output_amplitude: float


def predict_limit_cycle(controller: ct.LTI, plant: ct.LTI, limit: float = 1.0) -> LimitCycle | None:
    """Describing-function prediction of the weave of a loop whose actuator saturates at +-``limit``.

    The harmonic balance N(A) C(e^{jwT}) P(e^{jwT}) = -1 with N real in (0, 1] holds where the loop's phase is
    -180 deg and its gain |L| > 1; then N(A) = 1 / |L| gives A. Only crossings where the phase falls through
    -180 deg as the frequency rises give a stable cycle (Loeb's criterion), so only those are searched. A loop
    stable in the small (every -180 deg crossing below gain 1) has no such cycle: None.

    Parameters
    ----------
    controller, plant : ct.LTI
        Discrete systems of the same sample time (the saturation sits between them).
    limit : float
        The saturation's level (steering 1).

    Returns
    -------
    LimitCycle or None
        The cycle at the -180 deg crossing of largest loop gain above 1.
    """
    dt = plant.dt
    if not (plant.isdtime(strict=True) and controller.isdtime(strict=True)):
        raise ValueError("predict_limit_cycle needs discrete-time controller and plant")
    w = np.linspace(1e-3, math.pi / dt, 20_000)  # [rad/s] up to Nyquist
    loop = np.array([complex(controller(np.exp(1j * x * dt)) * plant(np.exp(1j * x * dt))) for x in w])
    # the phase falls through -180 deg as the frequency rises (third quadrant to second): a cycle there is
    # stable (a larger swing lowers N and the gain, a smaller one raises them); a rising crossing bounds
    # the region of large swings that diverge instead (the conditionally stable loop's low frequencies)
    crossing = np.nonzero((loop.imag[:-1] < 0) & (loop.imag[1:] >= 0) & (loop.real[:-1] < 0))[0]
    best = None
    for i in crossing:
        f = loop.imag[i] / (loop.imag[i] - loop.imag[i + 1]) if loop.imag[i] != loop.imag[i + 1] else 0.0
        wc = w[i] + f * (w[i + 1] - w[i])
        gain = abs(complex(controller(np.exp(1j * wc * dt)) * plant(np.exp(1j * wc * dt))))
        if gain > 1 and (best is None or gain > best[1]):
            best = (wc, gain)
    if best is None:
        return None
    wc, gain = best
    low, high = limit, limit * 1e6  # N falls monotonically from 1: bisect N(A) = 1 / gain
    for _ in range(200):
        mid = math.sqrt(low * high)
        low, high = (mid, high) if saturation_gain(mid, limit) > 1.0 / gain else (low, mid)
    amplitude = math.sqrt(low * high)
    first_harmonic = saturation_gain(amplitude, limit) * amplitude
    out = first_harmonic * abs(complex(plant(np.exp(1j * wc * dt))))
    return LimitCycle(wc / (2 * math.pi), gain, amplitude, out)


@dataclass(frozen=True)
class Weave:
    """The oscillation in a logged signal.

    Attributes
    ----------
    frequency : float
        Peak of the periodogram inside the band [Hz].
    amplitude : float
        Amplitude of a sinusoid with the band's power, sqrt(2) x its RMS [signal units].
    rms : float
        RMS of the signal's part inside the band [signal units].
    """

    frequency: float
    amplitude: float
    rms: float


def measure_weave(signal: np.ndarray, dt: float = DT, band: tuple[float, float] = WEAVE_BAND) -> Weave:
    """The dominant oscillation of ``signal`` (shape (T,), sampled every ``dt`` [s]) inside ``band`` [Hz].

    The mean and linear trend are removed, a Hann window applied, and the periodogram's peak inside the band
    taken as the frequency; the band's power (Parseval, window-corrected) gives the RMS.
    """
    x = np.asarray(signal, dtype=np.float64)
    if x.ndim != 1 or len(x) < 16 or not np.isfinite(x).all():
        raise ValueError(f"signal must be 1-D, finite, with at least 16 samples, got shape {x.shape}")
    lo, hi = band
    if not 0 <= lo < hi:
        raise ValueError(f"band must be (low, high) [Hz] with 0 <= low < high, got {band!r}")
    t = np.arange(len(x))
    x = x - np.polyval(np.polyfit(t, x, 1), t)
    window = np.hanning(len(x))
    spectrum = np.fft.rfft(x * window)
    freqs = np.fft.rfftfreq(len(x), dt)
    power = np.abs(spectrum) ** 2 / np.sum(window**2)  # per-bin mean-square contribution x N
    inside = (freqs >= lo) & (freqs <= hi)
    if not inside.any():
        raise ValueError(f"no frequency of a {len(x)}-sample signal at dt={dt} lies in {band} Hz")
    scale = np.where((freqs == 0) | (freqs == freqs[-1]), 1.0, 2.0)  # one-sided spectrum
    mean_square = float(np.sum(power[inside] * scale[inside]) / len(x))
    peak = float(freqs[inside][np.argmax(power[inside])])
    rms = math.sqrt(mean_square)
    return Weave(peak, math.sqrt(2.0) * rms, rms)


@dataclass(frozen=True)
class SteeringDesign:
    """A PD for the steering loop, chosen for its margins.

    Attributes
    ----------
    gains : PIDGains
        kp [1/rad], ki = 0, kd [s/rad] on the aim-point error in radians.
    derivative_time_constant : float
        Tf of the derivative's filter [s].
    report : SteeringReport
        The loop it closes on the design plant.
    """

    gains: PIDGains
    derivative_time_constant: float
    report: SteeringReport


def design_steering_pd(plant: ct.LTI, phase_margin: float = DESIGN_PHASE_MARGIN,
                       gain_margin: float = DESIGN_GAIN_MARGIN,
                       derivative_time_constant: float = DESIGN_DERIVATIVE_FILTER,
                       noise_gain: float = DESIGN_NOISE_GAIN) -> SteeringDesign:
    """The fastest PD (largest gain crossover) whose loop on ``plant`` keeps both margins and whose gain on
    frame-to-frame noise stays below ``noise_gain``.

    A grid over the derivative time Td = kd / kp (0 to 2 s) and kp (log-spaced, 0.05 to 10 per rad); each
    candidate is the exact discrete [ipclab.control.pid.StandardPID][]
    ([ipclab.control.transfer.standard_pid_tf][]) with the derivative filtered at
    ``derivative_time_constant``. The closed loop must be stable (its characteristic polynomial's roots inside
    the unit circle), the phase margin at every gain crossover at least ``phase_margin`` and the loop gain at
    every -180 deg crossing at most 1 / ``gain_margin``, and the controller's gain at Nyquist |C(-1)| = kp + 2
    kd / (2 Tf + dt) at most ``noise_gain``; the chosen design is reported by python-control
    ([steering_report][ipclab.control.steering_loop.steering_report]).

    Parameters
    ----------
    plant : ct.LTI
        The sampled steering plant
        ([SteeringPlant.aim_tf][ipclab.control.steering_loop.SteeringPlant.aim_tf]).
    phase_margin : float
        Least phase margin [deg].
    gain_margin : float
        Least (upper) gain margin [-].
    derivative_time_constant : float
        Tf [s].
    noise_gain : float
        Largest gain on an aim-point error alternating from frame to frame [1/rad]: what the waypoints'
        prediction noise reaches the steering with (the derivative's share grows with Td).

    Returns
    -------
    SteeringDesign

    Raises
    ------
    ValueError
        No PD on the grid keeps both margins.
    """
    import control as ct

    from ipclab.control.transfer import standard_pid_tf

    if not (phase_margin > 0 and gain_margin > 1 and derivative_time_constant >= 0 and noise_gain > 0):
        raise ValueError(f"need phase_margin > 0 [deg], gain_margin > 1, a filter >= 0 [s] and a noise gain "
                         f"> 0 [1/rad], got {phase_margin!r}, {gain_margin!r}, {derivative_time_constant!r}, "
                         f"{noise_gain!r}")
    if not plant.isdtime(strict=True):
        raise ValueError("design_steering_pd needs the sampled plant (SteeringPlant.aim_tf)")
    num, den = (np.atleast_1d(np.squeeze(c)) for c in ct.tfdata(plant))
    dt, tf_ = plant.dt, derivative_time_constant
    z = np.exp(1j * np.linspace(1e-3, math.pi, 4000))  # the unit circle up to Nyquist
    plant_response = np.polyval(num, z) / np.polyval(den, z)
    filter_den = np.array([tf_ + dt, -tf_])  # (Tf + dt) z - Tf
    best = None
    for td in np.linspace(0.0, 2.0, 41):
        for kp in np.geomspace(0.05, 10.0, 80):
            kd = kp * td
            if kp + 2.0 * kd / (2.0 * tf_ + dt) > noise_gain:
                break  # kp only grows along this row
            c_num = np.polyadd(kp * filter_den, kd * np.array([1.0, -1.0]))
            loop = np.polyval(c_num, z) / np.polyval(filter_den, z) * plant_response
            characteristic = np.polyadd(np.polymul(filter_den, den), np.polymul(c_num, num))
            if np.max(np.abs(np.roots(characteristic))) >= 1.0 - 1e-9:
                continue
            margins = _grid_margins(loop, z)
            if margins is None or margins[0] < phase_margin or margins[1] < gain_margin:
                continue
            if best is None or margins[2] > best[0]:
                best = (margins[2], PIDGains(float(kp), 0.0, float(kd)))
    if best is None:
        raise ValueError(f"no PD on the grid keeps a {phase_margin} deg phase margin and a {gain_margin} "
                         f"gain margin on this plant with a noise gain of at most {noise_gain} per rad")
    gains = best[1]
    controller = standard_pid_tf(gains, dt, tf_)
    return SteeringDesign(gains, tf_, steering_report(controller, plant))


def _grid_margins(loop: np.ndarray, z: np.ndarray) -> tuple[float, float, float] | None:
    """(smallest phase margin [deg], upper gain margin, highest crossover [rad/sample]) of a loop's frequency
    response on the unit circle; None if the gain never crosses 1."""
    gain = np.abs(loop)
    crosses = np.nonzero((gain[:-1] - 1.0) * (gain[1:] - 1.0) <= 0)[0]
    if not len(crosses):
        return None
    phase = np.angle(loop[crosses])  # (-pi, pi]: the margin is the distance from -pi
    pm = float(np.min(np.degrees(np.pi - np.abs(phase))))
    below = np.nonzero((loop.imag[:-1] < 0) & (loop.imag[1:] >= 0) & (loop.real[:-1] < 0))[0]
    at_180 = gain[below][gain[below] < 1.0]
    gm = float(1.0 / at_180.max()) if len(at_180) else math.inf
    return pm, gm, float(np.angle(z[crosses[-1]]))
