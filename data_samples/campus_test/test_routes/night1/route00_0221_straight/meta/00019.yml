ublox_latitude: 34.6945222
ublox_longitude: 137.420549
wit_EKF_rpy:
- -0.08149837158751583
- -0.1479754743467885
- 15.127469589824088
whill_local_position_xyz:
- 7.326138392892073
- 60.58942636331291
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.609166968582937
whill_steering: 0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.244444444444445
- 8.25925925925926
sim_time: 60.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0013891568750539628
- 0.003608271714060468
- -0.014067171631519545
wit_linear_acceleration_xyz:
- -0.01907844850405659
- -0.03049957411804986
- 9.821626288418333
wit_magnetic_field_xyz:
- 41.05008744386806
- -9.46764915123216
- -32.654606665560244
sim_true_position_xy:
- 50.50625282673058
- -51.76720285912578
sim_true_heading: 0.2797782186445703
sim_true_latitude: 34.69453335428168
sim_true_longitude: 137.42055122112146
sim_true_wheel_angular_velo:
- 8.268173416565086
- 8.227904293860867
sim_gnss_error_en:
- -0.2008760566006251
- -1.2378868710337183
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.99
sim_perturbation: ''
