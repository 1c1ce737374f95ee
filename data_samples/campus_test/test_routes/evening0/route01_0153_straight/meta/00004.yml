ublox_latitude: 34.6946747
ublox_longitude: 137.420545
wit_EKF_rpy:
- 0.10729014553987531
- 0.05739469711630654
- -166.30929898675055
whill_local_position_xyz:
- 38.971925083325196
- 7.61263235138124
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.4962268952549853
whill_steering: 0.06
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.125925925925927
- 8.051851851851852
sim_time: 39.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002461773628790002
- -0.002782698453849899
- -0.008884641652166667
wit_linear_acceleration_xyz:
- -0.009846296535231731
- 0.010544112198539924
- 9.82930629219527
wit_magnetic_field_xyz:
- -22.635998674337316
- -4.612820831919403
- -31.42672473223068
sim_true_position_xy:
- 48.598686441363974
- -35.21746761059609
sim_true_heading: -2.9065000234874225
sim_true_latitude: 34.694682538456604
sim_true_longitude: 137.42053040304938
sim_true_wheel_angular_velo:
- 8.103723836150783
- 8.089602901918182
sim_gnss_error_en:
- 1.3379933693237638
- -0.8673880589899342
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.06
- 0.98
sim_perturbation: ''
