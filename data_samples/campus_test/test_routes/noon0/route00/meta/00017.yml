ublox_latitude: 34.69577
ublox_longitude: 137.4186015
wit_EKF_rpy:
- 0.1325105037901205
- -0.22297958118219935
- 116.72878081475723
whill_local_position_xyz:
- 3.509367498439533
- 0.04527988771529195
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.04942570968752534
whill_steering: 0.19
whill_throttle: 0.84
whill_LR_wheel_angular_velo:
- 6.985185185185186
- 7.281481481481482
sim_time: 4.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002231050254300615
- -0.0006796768217424794
- 0.08417193631575913
wit_linear_acceleration_xyz:
- -0.0062005276689897654
- 0.11155166712981254
- 9.8269002441052
wit_magnetic_field_xyz:
- -2.115019476265119
- -35.64973926443799
- -31.588613904065415
sim_true_position_xy:
- -129.04425144283252
- 86.36420507633254
sim_true_heading: 2.027109484426637
sim_true_latitude: 34.69577850359351
sim_true_longitude: 137.4185916004775
sim_true_wheel_angular_velo:
- 7.010468943712252
- 7.2818432064950755
sim_gnss_error_en:
- 0.9087617370812622
- -0.9482263754448845
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
