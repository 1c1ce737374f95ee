ublox_latitude: 34.6948224
ublox_longitude: 137.4206674
wit_EKF_rpy:
- 0.19857770279557008
- 0.4170466102959232
- -72.37993945387025
whill_local_position_xyz:
- 22.503434197360324
- 89.20637953596685
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.11989354458898287
whill_steering: -0.01
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.200000000000001
- 8.155555555555555
sim_time: 94.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002885529681189232
- -0.0024812276215501524
- -0.014830249383234085
wit_linear_acceleration_xyz:
- -0.0600624409366277
- 0.017192285102779148
- 9.777918185131442
wit_magnetic_field_xyz:
- 15.487814934927965
- 21.622269059282967
- -31.90408082058489
sim_true_position_xy:
- 59.784260225976944
- -20.51945828374766
sim_true_heading: -1.245254381603885
sim_true_latitude: 34.69481502995256
sim_true_longitude: 137.42065248274764
sim_true_wheel_angular_velo:
- 8.18218508770933
- 8.142089832996826
sim_gnss_error_en:
- 1.369951715600957
- 0.822665178471774
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.97
sim_perturbation: ''
