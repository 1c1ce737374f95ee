ublox_latitude: 34.6944817
ublox_longitude: 137.4205756
wit_EKF_rpy:
- -0.177600128474682
- -0.2382777408088225
- 19.270005671614644
whill_local_position_xyz:
- 7.43372376590698
- 54.72859783109987
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.636906144736944
whill_steering: 0.03
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.162962962962963
- 8.22962962962963
sim_time: 57.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003537115559020581
- 0.003119487857052329
- 0.022466541238093104
wit_linear_acceleration_xyz:
- -0.003527253661128793
- -0.005016476143170053
- 9.83876024461845
wit_magnetic_field_xyz:
- 40.957302685056504
- -11.135520079046048
- -32.746414205242374
sim_true_position_xy:
- 52.20974265201534
- -57.124467779435776
sim_true_heading: 0.30017000402194194
sim_true_latitude: 34.69448506226564
sim_true_longitude: 137.42056981253938
sim_true_wheel_angular_velo:
- 8.196289011830714
- 8.260597033780453
sim_gnss_error_en:
- 0.5261532435164609
- -0.37727200811807216
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.98
sim_perturbation: ''
