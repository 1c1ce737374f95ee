ublox_latitude: 34.6942059
ublox_longitude: 137.4206637
wit_EKF_rpy:
- 0.2184544148153488
- 0.06222394120857321
- 15.856720717661007
whill_local_position_xyz:
- 9.378595948960502
- 24.00611161136104
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6322569966044376
whill_steering: 0.0
whill_throttle: 0.2
whill_LR_wheel_angular_velo:
- 1.577777777777778
- 1.562962962962963
sim_time: 31.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0015789071526016154
- -0.0026817134377929387
- 0.0001345076415079241
wit_linear_acceleration_xyz:
- -0.4439721254415416
- 0.036951125169572524
- 9.796120349420661
wit_magnetic_field_xyz:
- 41.55439411272181
- -9.79571499078635
- -32.331519402640616
sim_true_position_xy:
- 61.235614180461134
- -86.7035134455512
sim_true_heading: 0.29478984593672575
sim_true_latitude: 34.694218427712826
sim_true_longitude: 137.4206683179641
sim_true_wheel_angular_velo:
- 1.5719355991961035
- 1.5716044642669713
sim_gnss_error_en:
- -0.42115031457946567
- -1.3869170989731927
sim_target_speed: 0.4936599013304886
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.2
sim_perturbation: ''
