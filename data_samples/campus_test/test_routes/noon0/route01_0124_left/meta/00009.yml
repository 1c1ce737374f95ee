ublox_latitude: 34.6947429
ublox_longitude: 137.4205309
wit_EKF_rpy:
- 0.15368144438353865
- 0.3116068841426935
- 119.06663593849525
whill_local_position_xyz:
- 36.29484828192572
- -0.041880670312941064
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.16120462925026596
whill_steering: 0.34
whill_throttle: 0.79
whill_LR_wheel_angular_velo:
- 6.281481481481482
- 6.985185185185186
sim_time: 33.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0037511853872459556
- -0.003289561478732065
- 0.23152191348899542
wit_linear_acceleration_xyz:
- -0.008781947911073555
- 0.25546606597288984
- 9.78671126397458
wit_magnetic_field_xyz:
- -3.327819730914195
- -34.700090786506884
- -32.24865469134538
sim_true_position_xy:
- 48.73234678917398
- -27.363195142491644
sim_true_heading: 2.051725035646472
sim_true_latitude: 34.6947533391243
sim_true_longitude: 137.42053186226303
sim_true_wheel_angular_velo:
- 6.283157846139579
- 7.028824901483905
sim_gnss_error_en:
- -0.08552665461324092
- -1.1614998204827633
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.34
- 0.79
sim_perturbation: ''
