ublox_latitude: 34.6946381
ublox_longitude: 137.4205436
wit_EKF_rpy:
- 0.1064770642022939
- 0.27001691085005664
- -160.0829044487068
whill_local_position_xyz:
- 38.96386111595781
- 11.086441899947202
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5706984520361775
whill_steering: -0.06
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.340740740740742
- 8.177777777777779
sim_time: 44.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.004503122080536729
- -0.00275151151687131
- -0.03850338286688961
wit_linear_acceleration_xyz:
- -0.04607191970362505
- -0.030988208042129047
- 9.776063448445852
wit_magnetic_field_xyz:
- -23.479416187671916
- -1.7208968112041152
- -31.59932057999491
sim_true_position_xy:
- 49.71103385719732
- -38.8042197059218
sim_true_heading: -2.8193651017178496
sim_true_latitude: 34.69465020638653
sim_true_longitude: 137.42054254292907
sim_true_wheel_angular_velo:
- 8.358548095618405
- 8.226374245281264
sim_gnss_error_en:
- 0.0992360557707111
- -1.3383193817436587
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.06
- 1.0
sim_perturbation: ''
