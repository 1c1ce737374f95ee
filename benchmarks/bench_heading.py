"""Heading RMSE of ipclab's adaptive EKF against peer filters, like for like, on worlds it was not told about.

Run from the repository root (one thread; about 12 minutes on one core with the peers)::

    python benchmarks/bench_heading.py [--seeds 0 1 ... 9] [--out results/heading/comparison.json]
    python benchmarks/bench_heading.py --validate   # the drives and worlds tuning constants were chosen on
    python benchmarks/bench_heading.py --timing     # run_heading_ekf's time on one 5-minute drive

Worlds (:mod:`ipclab.heading.trace`): ``matched`` (the simulated sensor is the HWT905 model the paper's
filter is told), ``mis-specified`` (noise x2, steel structures 1.0 m from the path and a third one, a soft
iron that changed after the calibration), and worlds drawn by ``draw_world`` (noise scale, structure count and
distance, a soft-iron residual, a magnetometer tilted against the accelerometer): seeds 1 and 2 are reported,
seeds 101 and 102 (with drive seeds 100-102) are the validation worlds on which the constants of
``ipclab.heading.disturbance.FieldCheck`` were chosen. Reported drives: seeds 0-9, none of which was used to
choose anything.

Like for like: every method gets the same raw gyro, accelerometer and ellipsoid-fit-calibrated magnetometer of
one 5-minute 50 Hz drive, and nothing else:

- ``ipclab adaptive`` (``ipclab.heading.adaptive.run_adaptive_heading`` with its defaults: BMX160 datasheet
  figures, then the standstill's; tilt filter, disturbance detector, adapted magnetometer noise, learned
  residual), and the same with the datasheet's figures only (``standstill=False``); ``ipclab paper EKF``
  (``HeadingEKFConfig()``, told the simulated sensor's noise, accelerometer tilt);
- the peers (``pip install ahrs imufusion``, the ``peers`` extra): x-io Fusion (``imufusion``, NWU, the
  settings of its own Python example: gain 0.5, +-2000 deg/s, acceleration and magnetic rejection 10 deg,
  recovery after 5 s), ahrs's Madgwick and Mahony (their defaults), ahrs's EKF (told the campus's magnetic
  dip and the nominal sensor noise, as ipclab's paper EKF is). Their yaw is turned into ipclab's heading
  (counter-clockwise from true north) by a convention checked on noise-free data first.

Then the rows with inputs the peers never get: the wheel speed, and the wheel speed with the GNSS course over
ground. Printed: RMSE [deg] per drive and the median, per world, and on how many drives the adaptive filter
is below every peer; ``--out`` writes the same as JSON (``results/heading/comparison.json`` is what README and
notebook 03 quote).
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import json  # noqa: E402
import math  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from ipclab.heading.adaptive import AdaptiveHeadingConfig, run_adaptive_heading  # noqa: E402
from ipclab.heading.batch import run_heading_ekf  # noqa: E402
from ipclab.heading.disturbance import FieldCheck  # noqa: E402
from ipclab.heading.ekf import HeadingEKFConfig  # noqa: E402
from ipclab.heading.field import CAMPUS_INCLINATION_DEG  # noqa: E402
from ipclab.heading.imu import STANDARD_GRAVITY, Imu9Axis, ImuConfig  # noqa: E402
from ipclab.heading.measurements import CAMPUS_DECLINATION  # noqa: E402
from ipclab.heading.trace import (  # noqa: E402
    MATCHED_WORLD,
    MISSPECIFIED_WORLD,
    draw_world,
    simulate_imu_trace,
)
from ipclab.route.geodesy import wrap_angle  # noqa: E402

RIGHT = math.pi / 2  # [rad] Mahony's yaw is counted from east
REPORT_WORLD_SEEDS = (1, 2)  # draw_world seeds of the reported drawn worlds
VALIDATION_WORLD_SEEDS = (101, 102)  # and of the validation worlds
REPORT_SEEDS = tuple(range(10))  # drive seeds reported
VALIDATION_SEEDS = (100, 101, 102)  # drive seeds the constants were chosen on
ADAPTIVE = "ipclab adaptive"
DATASHEET_ONLY = "ipclab adaptive, datasheet figures only (no standstill)"
PAPER = "ipclab paper EKF"
# rows with extra inputs: name -> (wheel speed, GNSS course, adaptive filter?)
EXTRA_ROWS = {
    "ipclab adaptive + wheel speed": (True, False, True),
    "ipclab adaptive + wheel speed + GNSS course": (True, True, True),
    "ipclab paper EKF + wheel speed + residual + GNSS course": (True, True, False),
}


def _yaw(q: np.ndarray) -> np.ndarray:
    """Yaw [rad] of quaternions ``[w, x, y, z]``, shape (N, 4) -> (N,)."""
    w, x, y, z = np.asarray(q, float).T
    return np.arctan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def peer_filters() -> dict:
    """Installed peer filters: name -> function(gyro, accel, calibrated mag, rate) -> heading [rad]."""
    peers = {}
    try:
        import imufusion
    except ImportError:
        imufusion = None
    try:
        from ahrs.filters import EKF, Madgwick, Mahony
    except ImportError:
        EKF = Madgwick = Mahony = None
    # Conventions checked by check_peer_conventions: Madgwick, Fusion (NWU) and the ahrs EKF (NED frame, fed
    # the FRD body axes) give the magnetic heading as their yaw, Mahony the magnetic heading + 90 deg. (The
    # ahrs EKF's ENU frame passes a static check but turns the wrong way.)
    if imufusion is not None:
        def fusion(g, a, m, rate):
            ahrs = imufusion.Ahrs()
            settings = imufusion.AhrsSettings()
            settings.convention = imufusion.CONVENTION_NWU
            settings.sample_rate = int(round(rate))
            settings.gain, settings.gyroscope_range = 0.5, 2000  # the settings of Fusion's Python example
            settings.acceleration_rejection = settings.magnetic_rejection = 10
            settings.rejection_timeout = int(round(5 * rate))
            ahrs.set_settings(settings)
            ahrs.set_sample_period(1.0 / rate)
            gd, ag = np.degrees(g), a / STANDARD_GRAVITY
            q = np.empty((len(g), 4))
            for k in range(len(g)):
                ahrs.update(gd[k], ag[k], m[k])
                q[k] = ahrs.get_quaternion()
            return _yaw(q)
        peers["x-io Fusion"] = fusion
    if Madgwick is not None:
        peers["ahrs Madgwick"] = lambda g, a, m, rate: _yaw(Madgwick(gyr=g, acc=a, mag=m, frequency=rate).Q)
        peers["ahrs Mahony"] = lambda g, a, m, rate: (_yaw(Mahony(gyr=g, acc=a, mag=m, frequency=rate).Q)
                                                      - RIGHT)
        frd = np.array([1.0, -1.0, -1.0])  # FLU -> FRD body axes
        nominal = ImuConfig()

        def ahrs_ekf(g, a, m, rate):
            # Variances per sample, in the units the filter uses: rad^2/s^2, and g^2 and |B|^2 (it normalises
            # the accelerometer and the magnetometer).
            noises = [nominal.gyro_noise_density**2 * rate,
                      (nominal.accel_noise_density * math.sqrt(rate) / nominal.gravity) ** 2,
                      (nominal.mag_noise_std / (nominal.field_nt * 1e-3)) ** 2]
            return _yaw(EKF(gyr=g * frd, acc=a * frd, mag=m * frd, frequency=rate, frame="NED",
                            magnetic_ref=CAMPUS_INCLINATION_DEG, noises=noises).Q)
        peers["ahrs EKF"] = ahrs_ekf
    return {name: _true_heading(f) for name, f in peers.items()}


def _true_heading(yaw_filter):
    """A peer's magnetic heading turned into ipclab's heading from true north."""
    return lambda g, a, m, rate: wrap_angle(yaw_filter(g, a, m, rate) - CAMPUS_DECLINATION)


def check_peer_conventions(peers: dict) -> None:
    """Every peer must follow a noise-free, slightly tilted IMU that stands 20 s, then turns at 0.3 rad/s
    (within 5 deg: a wrong axis or sign convention is off by tens of degrees)."""
    quiet = ImuConfig(gyro_noise_density=0.0, gyro_bias_random_walk=0.0, gyro_turn_on_bias_std=0.0,
                      accel_noise_density=0.0, accel_turn_on_bias_std=0.0, mag_noise_std=0.0)
    for start_deg in (30.0, -100.0):
        imu = Imu9Axis(quiet)
        rate = np.where(np.arange(2000) >= 1000, 0.3, 0.0)
        heading = math.radians(start_deg) + np.cumsum(rate) * 0.02
        s = [imu.read(h, w, 0.02, roll=0.05, pitch=-0.03) for h, w in zip(heading, rate)]
        g, a = np.array([x.gyro for x in s]), np.array([x.accel for x in s])
        m = imu.true_calibration.apply(np.array([x.mag for x in s]))
        for name, f in peers.items():
            err = np.degrees(np.abs(wrap_angle(f(g, a, m, 50.0) - heading)))[[999, 1499, 1999]]
            if err.max() > 5.0:  # a wrong convention is off by tens of degrees; their lag is ~2 deg
                raise SystemExit(f"{name}: convention check failed from {start_deg} deg: errors {err}")


def rmse_deg(estimate: np.ndarray, true: np.ndarray) -> float:
    """Root-mean-square wrapped heading error [deg]."""
    return float(np.degrees(np.sqrt(np.mean(wrap_angle(estimate - true) ** 2))))


def worlds(validate: bool) -> list:
    """The matched, the mis-specified and the drawn worlds (validation or reported ones)."""
    seeds = VALIDATION_WORLD_SEEDS if validate else REPORT_WORLD_SEEDS
    return [MATCHED_WORLD, MISSPECIFIED_WORLD, *(draw_world(s) for s in seeds)]


def evaluate_world(world, seeds, peers: dict, configs: dict | None = None) -> dict[str, list[float]]:
    """RMSE [deg] of every method on every drive of one world: name -> one value per seed."""
    if configs is None:
        configs = {ADAPTIVE: AdaptiveHeadingConfig(), DATASHEET_ONLY: AdaptiveHeadingConfig(standstill=False)}
    rmse: dict[str, list[float]] = {}
    for seed in seeds:
        drive = simulate_imu_trace(seed, world=world)
        cal = drive.calibration
        for name, cfg in configs.items():
            track = run_adaptive_heading(drive.gyro, drive.accel, drive.mag, drive.dt, None, None, cfg, cal)
            rmse.setdefault(name, []).append(rmse_deg(track.heading, drive.heading))
        paper = run_heading_ekf(drive.gyro, drive.accel, drive.mag, drive.dt, None, None, HeadingEKFConfig(),
                                cal)
        rmse.setdefault(PAPER, []).append(rmse_deg(paper.heading, drive.heading))
        m = cal.apply(drive.mag)
        for name, f in peers.items():
            estimate = f(drive.gyro, drive.accel, m, drive.rate)
            rmse.setdefault(name, []).append(rmse_deg(estimate, drive.heading))
        for name, (speed, gnss, adaptive) in EXTRA_ROWS.items():
            v, fixes = drive.speed if speed else None, drive.gnss if gnss else None
            if adaptive:
                track = run_adaptive_heading(drive.gyro, drive.accel, drive.mag, drive.dt, v, fixes, None,
                                             cal)
            else:
                track = run_heading_ekf(drive.gyro, drive.accel, drive.mag, drive.dt, v, fixes,
                                        HeadingEKFConfig(residual_harmonics=2), cal)
            rmse.setdefault(name, []).append(rmse_deg(track.heading, drive.heading))
    return rmse


def time_filter(repeats: int) -> None:
    """Wall-clock and CPU time of one 5-minute 50 Hz drive: the paper's EKF and the adaptive filter."""
    drive = simulate_imu_trace(0, world=MATCHED_WORLD)
    n = len(drive.t)
    calls = {
        "paper EKF": lambda: run_heading_ekf(drive.gyro, drive.accel, drive.mag, drive.dt, None, None,
                                             HeadingEKFConfig(), drive.calibration),
        "adaptive": lambda: run_adaptive_heading(drive.gyro, drive.accel, drive.mag, drive.dt, None, None,
                                                 None, drive.calibration),
    }
    for name, call in calls.items():
        call()
        wall, cpu = [], []
        for _ in range(repeats):
            start, start_cpu = time.perf_counter(), time.process_time()
            call()
            wall.append(time.perf_counter() - start)
            cpu.append(time.process_time() - start_cpu)
        w, c = statistics.median(wall), statistics.median(cpu)
        print(f"{name:10s} {n} samples (5 min at 50 Hz): wall {w:.3f} s, CPU {c:.3f} s "
              f"= {1e6 * c / n:.1f} us a sample (median of {repeats})")


def summarise(world_name: str, seeds, rmse: dict[str, list[float]], peer_names) -> dict:
    """Print one world's table; return its JSON record."""
    print(f"\nworld: {world_name}; heading RMSE [deg] per drive seed, and the median")
    print(f"  {'method':55s} " + " ".join(f"{s:>6d}" for s in seeds) + "  median")
    for name, values in rmse.items():
        row = " ".join(f"{v:6.3f}" for v in values)
        print(f"  {name:55s} {row}  {statistics.median(values):6.3f}")
    record = {"seeds": list(seeds), "rmse_deg": rmse,
              "median_deg": {k: statistics.median(v) for k, v in rmse.items()}}
    if peer_names:
        best = [min(rmse[p][i] for p in peer_names) for i in range(len(seeds))]
        wins = sum(a < b for a, b in zip(rmse[ADAPTIVE], best))
        record["adaptive_below_every_peer"] = wins
        print(f"  {ADAPTIVE} below every peer on {wins} of {len(seeds)} drives")
    return record


PEERS = ("ahrs EKF", "ahrs Madgwick", "ahrs Mahony", "x-io Fusion")


def markdown_table(comparison: dict) -> str:
    """The README's heading table from a ``--out`` file: median RMSE [deg] per world and method, and the
    drives on which the adaptive filter is below every peer."""
    names = list(comparison["worlds"])
    lines = ["| median heading RMSE [deg], 10 drives | " + " | ".join(names) + " |",
             "|---|" + "---|" * len(names)]
    rows = [(f"IMU only: {m}", m) for m in (ADAPTIVE, DATASHEET_ONLY, PAPER, *PEERS)]
    rows += [(m, m) for m in EXTRA_ROWS]
    for label, method in rows:
        values = [comparison["worlds"][n]["median_deg"][method] for n in names]
        lines.append(f"| {label} | " + " | ".join(f"{v:.2f}" for v in values) + " |")
    wins = [comparison["worlds"][n]["adaptive_below_every_peer"] for n in names]
    lines.append(f"| drives on which {ADAPTIVE} is below every peer | "
                 + " | ".join(f"{w} of {len(comparison['worlds'][n]['seeds'])}" for w, n in zip(wins, names))
                 + " |")
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=None, help="drive seeds (default 0-9)")
    parser.add_argument("--validate", action="store_true",
                        help="the validation worlds and drives, with the detector's candidate settings")
    parser.add_argument("--no-peers", action="store_true", help="skip the peer filters even if installed")
    parser.add_argument("--timing", action="store_true", help="only time the filters")
    parser.add_argument("--repeats", type=int, default=5, help="timing repeats")
    parser.add_argument("--out", type=Path, default=None, help="write the tables as JSON here")
    parser.add_argument("--markdown", type=Path, default=None,
                        help="only print the README's table of an --out file")
    args = parser.parse_args()
    if args.markdown is not None:
        print(markdown_table(json.loads(args.markdown.read_text())), end="")
        return
    if args.timing:
        time_filter(args.repeats)
        return
    peers = {} if args.no_peers else peer_filters()
    if peers:
        check_peer_conventions(peers)
    else:
        print("peer filters: none (pip install ahrs imufusion, or the 'peers' extra, to compare)")
    seeds = args.seeds or list(VALIDATION_SEEDS if args.validate else REPORT_SEEDS)
    configs = None
    if args.validate:  # the candidates the detector's tolerances were chosen from (the middle one won)
        tight, loose = FieldCheck(0.02, math.radians(1.0)), FieldCheck(0.05, math.radians(3.0))
        configs = {ADAPTIVE: AdaptiveHeadingConfig(),
                   "detector tight (2 %, 1 deg)": AdaptiveHeadingConfig(field_check=tight),
                   "detector loose (5 %, 3 deg)": AdaptiveHeadingConfig(field_check=loose),
                   "no detector": AdaptiveHeadingConfig(disturbance_detector=False)}
    out = {"validation": args.validate, "worlds": {}}
    for world in worlds(args.validate):
        rmse = evaluate_world(world, seeds, peers, configs)
        out["worlds"][world.name] = summarise(world.name, seeds, rmse, list(peers))
    if args.out is not None:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps(out, indent=1) + "\n")
        print(f"\nwrote {args.out}")


if __name__ == "__main__":
    main()
