ublox_latitude: 34.694504
ublox_longitude: 137.4205728
wit_EKF_rpy:
- 0.27485968016925794
- 0.19879843443220838
- 16.871661779943476
whill_local_position_xyz:
- 7.959275480970531
- 56.97461687858274
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6209718484537037
whill_steering: -0.01
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.25925925925926
- 8.281481481481482
sim_time: 57.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0015381808753138237
- -0.0013363448331248809
- 0.012784677101929156
wit_linear_acceleration_xyz:
- -0.034154002266093005
- 0.06140586126261795
- 9.84338643929923
wit_magnetic_field_xyz:
- 41.14781107702295
- -10.139755246790502
- -31.978348956701456
sim_true_position_xy:
- 51.549550922820565
- -54.97013145319933
sim_true_heading: 0.3035230147420478
sim_true_latitude: 34.694504482107924
sim_true_longitude: 137.4205626073964
sim_true_wheel_angular_velo:
- 8.280726183953067
- 8.313818148728942
sim_gnss_error_en:
- 0.9340004773380081
- -0.05055508046909278
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 1.0
sim_perturbation: ''
