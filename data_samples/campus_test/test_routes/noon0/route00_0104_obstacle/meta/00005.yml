ublox_latitude: 34.6941859
ublox_longitude: 137.4206873
wit_EKF_rpy:
- 0.11333106908487157
- 0.15000972927702103
- 18.521902629258122
whill_local_position_xyz:
- 9.594695203926788
- 19.798613526912035
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.644513991014913
whill_steering: 0.02
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.11111111111111
- 8.177777777777779
sim_time: 27.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.003825445647446471
- -0.0007663650670846808
- 0.011479423739491453
wit_linear_acceleration_xyz:
- -0.025655378858222375
- 0.032758977017518204
- 9.798955729004572
wit_magnetic_field_xyz:
- 40.989660406970124
- -11.385636062085338
- -31.41560963591096
sim_true_position_xy:
- 62.479751224754985
- -90.73148206585837
sim_true_heading: 0.3035170418410922
sim_true_latitude: 34.694182118365326
sim_true_longitude: 137.4206818960251
sim_true_wheel_angular_velo:
- 8.135490098113062
- 8.168613918360721
sim_gnss_error_en:
- 0.4969679949724748
- 0.41596257644326173
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.97
sim_perturbation: ''
