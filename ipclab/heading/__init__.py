"""Heading: the bearing theta_ro of Eq. 12 from a 9-axis IMU, with an EKF (paper Sec. III-A; notebook 03).

The sensor side, then the estimators, then their evaluation:

- [ipclab.heading.field][]: the Earth's magnetic field at the campus, a dipole's field, the body-to-world
  rotation;
- [ipclab.heading.imu][]: the WitMotion HWT905 (accelerometer, gyro, magnetometer) and its calibration;
- [ipclab.heading.measurements][]: what every estimator reads from the IMU: tilt, the tilt-compensated
  magnetometer heading, the gyro's heading rate, the NIS gates;
- [ipclab.heading.ekf][]: the heading EKF (filterpy's equations) and its configuration;
- [ipclab.heading.residual][]: the magnetometer residual the EKF can learn (what a calibration leaves);
- [ipclab.heading.complementary][]: the complementary filter, the baseline it is measured against;
- [ipclab.heading.course][]: GNSS course over ground as a heading measurement;
- [ipclab.heading.batch][]: the EKF run over a whole recorded drive;
- [ipclab.heading.trace][]: a simulated IMU trace of a scripted campus drive, in a matched, a
  mis-specified or a drawn world;
- [ipclab.heading.evaluation][]: every heading method on such a trace: RMSE, gate and NIS consistency;
- the adaptive filter for an IMU it was not told about: [ipclab.heading.datasheet][] (the noise figures it
  starts from), [ipclab.heading.standstill][] (bias and noise measured before the vehicle moves),
  [ipclab.heading.tilt][] (a tilt that turns do not bend), [ipclab.heading.disturbance][] (the field's length
  and dip), and [ipclab.heading.adaptive][], which puts them in front of the EKF.
"""

from ipclab._lazy import lazy_face

# name -> the module of this package that defines it (loaded on first use, PEP 562)
__getattr__, __dir__, __all__ = lazy_face(__name__, {
    "AdaptiveHeadingConfig": "adaptive", "adaptive_inputs": "adaptive", "run_adaptive_heading": "adaptive",
    "run_heading_ekf": "batch",
    "ComplementaryFilter": "complementary",
    "BMX160": "datasheet", "ImuDatasheet": "datasheet",
    "FieldCheck": "disturbance", "field_disturbed": "disturbance",
    "HeadingEKF": "ekf", "HeadingEKFConfig": "ekf",
    "evaluate_filters": "evaluation", "evaluate_heading": "evaluation",
    "earth_field_enu": "field", "earth_field_ned": "field",
    "fit_ellipsoid": "imu", "Imu9Axis": "imu", "ImuConfig": "imu", "MagCalibration": "imu",
    "CHI2_1DOF_2_5": "measurements", "CHI2_1DOF_97_5": "measurements", "CHI2_1DOF_99": "measurements",
    "heading_to_wit_rpy": "measurements", "integrate_gyro": "measurements",
    "magnetometer_heading": "measurements",
    "distortion_to_residual": "residual",
    "CAMPUS_TRACE_DISTURBANCES": "trace", "HeadingWorld": "trace", "MATCHED_WORLD": "trace",
    "MISSPECIFIED_WORLD": "trace", "draw_world": "trace", "simulate_imu_trace": "trace",
    "measure_standstill": "standstill", "Standstill": "standstill",
    "TiltConfig": "tilt", "TiltFilter": "tilt",
})
