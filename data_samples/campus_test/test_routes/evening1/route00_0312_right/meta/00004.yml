ublox_latitude: 34.6946976
ublox_longitude: 137.4204929
wit_EKF_rpy:
- -0.012120939133921317
- -0.2429684297675988
- 18.374293915208355
whill_local_position_xyz:
- 5.714839897657003
- 80.88412030665428
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6297689031882427
whill_steering: -0.11
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.281481481481482
- 8.11111111111111
sim_time: 79.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002449914872594877
- 0.0014650576603679494
- -0.03501011157330504
wit_linear_acceleration_xyz:
- -0.0028057220338164428
- -0.04778236008956631
- 9.81900696630045
wit_magnetic_field_xyz:
- 41.06132639013472
- -11.044322979406154
- -32.25943044512159
sim_true_position_xy:
- 44.481770125135334
- -31.99481350881005
sim_true_heading: 0.29072681350913365
sim_true_latitude: 34.69471158857617
sim_true_longitude: 137.42048547144964
sim_true_wheel_angular_velo:
- 8.289700372068063
- 8.164372076752754
sim_gnss_error_en:
- 0.6803450690197927
- -1.5476052809347614
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.11
- 0.99
sim_perturbation: ''
