"""Heading RMSE of ipclab's EKF against peer filters on the same simulated drives, and its speed.

Run from the repository root::

    python benchmarks/bench_heading.py [--seeds 0 1 2 3 4 5] [--no-peers] [--repeats 5]

For each world of :mod:`ipclab.heading.trace` (``matched``: the filter's noise model is the simulated
sensor's; ``mis-specified``: gyro, accelerometer and magnetometer noise x2, the steel structures 1.0 m from
the path instead of 1.5 m and a third one, a soft iron that changed after the calibration and leaves a
1.5 deg heading error of two cycles per turn) and each seed, one 5-minute 50 Hz drive is simulated and
every method filters the same raw samples with the same ellipsoid-fit calibration:

- ipclab's ``HeadingEKF`` as the paper describes it (heading and gyro bias), with the learned magnetometer
  residual (``residual_harmonics=2``), with GNSS course over ground, with both, and with both plus a
  residual offset state; the complementary filter and the magnetometer alone;
- peer filters when installed (``pip install ahrs imufusion``, the ``peers`` extra): x-io Fusion
  (``imufusion``, NWU convention, the settings of its own example: gain 0.5, +-2000 deg/s, acceleration
  and magnetic rejection 10 deg, recovery after 5 s), ahrs's Madgwick and Mahony (their defaults), and
  ahrs's EKF (told the campus's magnetic dip and the same nominal sensor noise ipclab's EKF is told).
  Peers get the calibrated magnetometer; their yaw is turned into ipclab's heading (counter-clockwise from
  true north) by a convention checked on noise-free data first. None of them can use the wheel speed or
  GNSS.

It prints the RMSE of every method and seed, the medians, the mean NIS of the EKF's undisturbed
magnetometer updates (chi-square, 1 degree of freedom: 1 when the noise model is right),
and the time ``run_heading_ekf`` takes on a 5-minute 50 Hz drive (15,000 samples) on one core, wall-clock
and CPU (CPU time ignores waits on a busy machine). Targets (issue 16): median RMSE <= 0.5 deg in the
mis-specified world with residual and GNSS course, below every peer; matched world no worse than 0.20 deg;
under 1 s for the 5-minute drive.
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import math  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from ipclab.heading.batch import run_heading_ekf  # noqa: E402
from ipclab.heading.ekf import HeadingEKFConfig  # noqa: E402
from ipclab.heading.evaluation import evaluate_filters  # noqa: E402
from ipclab.heading.field import CAMPUS_INCLINATION_DEG  # noqa: E402
from ipclab.heading.imu import STANDARD_GRAVITY, Imu9Axis, ImuConfig  # noqa: E402
from ipclab.heading.measurements import CAMPUS_DECLINATION  # noqa: E402
from ipclab.heading.trace import MATCHED_WORLD, MISSPECIFIED_WORLD, simulate_imu_trace  # noqa: E402
from ipclab.route.geodesy import wrap_angle  # noqa: E402

RIGHT = math.pi / 2  # [rad] Mahony's yaw is counted from east
VARIANTS = {  # name: (config, fuse GNSS course)
    "ekf": (HeadingEKFConfig(), False),
    "ekf+residual": (HeadingEKFConfig(residual_harmonics=2), False),
    "ekf+gnss": (HeadingEKFConfig(), True),
    "ekf+residual+gnss": (HeadingEKFConfig(residual_harmonics=2), True),
    "ekf+residual+offset+gnss": (HeadingEKFConfig(residual_harmonics=2, residual_offset=True), True),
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
    return float(np.degrees(np.sqrt(np.mean(wrap_angle(estimate - true) ** 2))))


def evaluate(world, seeds, peers) -> tuple[dict, dict]:
    """RMSE [deg] per method and seed, and the EKF variants' mean NIS, for one world."""
    rmse: dict[str, list[float]] = {}
    nis: dict[str, list[float]] = {}
    for seed in seeds:
        drive = simulate_imu_trace(seed, world=world)
        for name, (cfg, gnss) in VARIANTS.items():
            r = evaluate_filters(drive, cfg, gnss=gnss)
            rmse.setdefault(name, []).append(r.rmse()["ekf"])
            nis.setdefault(name, []).append(float(r.nis[~r.disturbed].mean()))
            if name == "ekf":
                for base in ("complementary", "magnetometer"):
                    rmse.setdefault(base, []).append(r.rmse()[base])
        m = drive.calibration.apply(drive.mag)
        for name, f in peers.items():
            estimate = f(drive.gyro, drive.accel, m, drive.rate)
            rmse.setdefault(name, []).append(rmse_deg(estimate, drive.heading))
    return rmse, nis


def time_filter(repeats: int) -> None:
    """Wall-clock and CPU time of run_heading_ekf on one 5-minute 50 Hz drive, default and full filter."""
    drive = simulate_imu_trace(0, world=MATCHED_WORLD)
    n = len(drive.t)
    for name in ("ekf", "ekf+residual+gnss"):
        cfg, gnss = VARIANTS[name]
        def call(cfg=cfg, gnss=gnss):
            return run_heading_ekf(drive.gyro, drive.accel, drive.mag, drive.dt, drive.speed,
                                   drive.gnss if gnss else None, cfg, drive.calibration)
        call()
        wall, cpu = [], []
        for _ in range(repeats):
            start, start_cpu = time.perf_counter(), time.process_time()
            call()
            wall.append(time.perf_counter() - start)
            cpu.append(time.process_time() - start_cpu)
        w, c = statistics.median(wall), statistics.median(cpu)
        print(f"run_heading_ekf {name:20s} {n} samples (5 min at 50 Hz): wall {w:.3f} s, CPU {c:.3f} s "
              f"= {1e6 * c / n:.1f} us a sample (median of {repeats})")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=list(range(6)))
    parser.add_argument("--no-peers", action="store_true", help="skip the peer filters even if installed")
    parser.add_argument("--repeats", type=int, default=5, help="timing repeats")
    args = parser.parse_args()
    peers = {} if args.no_peers else peer_filters()
    if peers:
        check_peer_conventions(peers)
    else:
        print("peer filters: none (pip install ahrs imufusion, or the 'peers' extra, to compare)")
    time_filter(args.repeats)
    for world in (MATCHED_WORLD, MISSPECIFIED_WORLD):
        rmse, nis = evaluate(world, args.seeds, peers)
        print(f"\nworld: {world.name}; heading RMSE [deg] per seed, and the median")
        print(f"  {'method':26s} " + " ".join(f"{s:>6d}" for s in args.seeds) + "  median  mean NIS")
        for name, values in rmse.items():
            extra = f"  {statistics.mean(nis[name]):7.2f}" if name in nis else ""
            print(f"  {name:26s} " + " ".join(f"{v:6.3f}" for v in values)
                  + f"  {statistics.median(values):6.3f}{extra}")
        if peers:
            best = min(statistics.median(rmse[p]) for p in peers)
            full = statistics.median(rmse["ekf+residual+gnss"])
            print(f"  ekf+residual+gnss median {full:.3f} deg, best peer median {best:.3f} deg: "
                  f"{'below every peer' if full < best else 'NOT below every peer'}")


if __name__ == "__main__":
    main()
