ublox_latitude: 34.6942802
ublox_longitude: 137.4206959
wit_EKF_rpy:
- 0.06949829028239261
- -0.35631203168307757
- -162.80560982735076
whill_local_position_xyz:
- 39.47594597266431
- 53.474138273619026
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5399902362816138
whill_steering: 0.0
whill_throttle: 0.57
whill_LR_wheel_angular_velo:
- 6.651851851851852
- 6.5851851851851855
sim_time: 76.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0009861011960739627
- -0.0025322198866995515
- -0.015296490930654449
wit_linear_acceleration_xyz:
- -0.339146973607795
- -0.0024462016892899136
- 9.78517075195432
wit_magnetic_field_xyz:
- -22.40801158922179
- -2.2947888701241137
- -30.796495745827325
sim_true_position_xy:
- 62.074569155958706
- -79.0793232304849
sim_true_heading: -2.866147678315853
sim_true_latitude: 34.69428715431389
sim_true_longitude: 137.42067747477563
sim_true_wheel_angular_velo:
- 6.631773737165101
- 6.5891069620174925
sim_gnss_error_en:
- 1.6895441547397338
- -0.7767953331871713
sim_target_speed: 0.7011464206119948
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.57
sim_perturbation: ''
