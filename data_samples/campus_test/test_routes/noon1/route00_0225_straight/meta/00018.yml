ublox_latitude: 34.6945372
ublox_longitude: 137.4205648
wit_EKF_rpy:
- 0.3173502419185254
- -0.09244868012958235
- 16.527103112253336
whill_local_position_xyz:
- 7.792531282822987
- 61.00143235279057
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6139120000708531
whill_steering: 0.03
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.200000000000001
- 8.251851851851852
sim_time: 60.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0013597858239440637
- -0.0008540356448339501
- 0.020040875896548602
wit_linear_acceleration_xyz:
- -0.02861354857051171
- 0.07739148439537709
- 9.8111602868876
wit_magnetic_field_xyz:
- 40.78869811897066
- -10.51065109745161
- -32.38325654868271
sim_true_position_xy:
- 50.371736878084135
- -51.10185073097304
sim_true_heading: 0.29795858035301714
sim_true_latitude: 34.6945393519642
sim_true_longitude: 137.42054975306502
sim_true_wheel_angular_velo:
- 8.231700270992484
- 8.294469219176536
sim_gnss_error_en:
- 1.3811351361127187
- -0.2345391246620499
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 1.0
sim_perturbation: ''
