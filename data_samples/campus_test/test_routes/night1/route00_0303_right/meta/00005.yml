ublox_latitude: 34.6947088
ublox_longitude: 137.4204828
wit_EKF_rpy:
- 0.0900061654880537
- -0.19109130071901212
- 13.644481857510772
whill_local_position_xyz:
- 6.20284099738236
- 81.6283771978964
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.578714585000414
whill_steering: -0.15
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.296296296296296
- 8.162962962962963
sim_time: 77.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0014016530762176378
- 0.002301083959860002
- -0.06240319472157441
wit_linear_acceleration_xyz:
- 0.03284945898007395
- -0.06052415559654624
- 9.84935499885925
wit_magnetic_field_xyz:
- 41.38524900717279
- -8.611955021605862
- -33.29042145703687
sim_true_position_xy:
- 44.36079912259567
- -31.645653032463247
sim_true_heading: 0.2521832107730493
sim_true_latitude: 34.69471473601451
sim_true_longitude: 137.4204841511975
sim_true_wheel_angular_velo:
- 8.320120925840657
- 8.120358511784543
sim_gnss_error_en:
- -0.12110279144586772
- -0.6633382695324881
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.15
- 1.0
sim_perturbation: ''
