ublox_latitude: 34.6957818
ublox_longitude: 137.4186099
wit_EKF_rpy:
- -0.043485631159523946
- 0.41566152405856077
- 114.06921494127678
whill_local_position_xyz:
- 0.8836511285154393
- 0.004910632885793139
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.008704031528676114
whill_steering: 0.01
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 6.237037037037037
- 6.185185185185185
sim_time: 1.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0017124603853785727
- -0.0027815446397870982
- 0.007680524540356315
wit_linear_acceleration_xyz:
- 0.18456208479309003
- -0.0010807952940835308
- 9.785735461627631
wit_magnetic_field_xyz:
- -0.43128757386054717
- -35.29160802980072
- -32.52766137706983
sim_true_position_xy:
- -126.64767182883769
- 87.44104207275826
sim_true_heading: 1.9862911769297718
sim_true_latitude: 34.69578821081009
sim_true_longitude: 137.41861775678223
sim_true_wheel_angular_velo:
- 6.191097867073949
- 6.213503103173393
sim_gnss_error_en:
- -0.721487700416458
- -0.7067523846453722
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
