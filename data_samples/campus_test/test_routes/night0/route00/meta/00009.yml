ublox_latitude: 34.69579
ublox_longitude: 137.4186137
wit_EKF_rpy:
- -0.1747631688588029
- 0.1109368093234318
- 113.4157727067138
whill_local_position_xyz:
- 1.3670530028584824
- -0.0017479339085588977
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.003936108551107294
whill_steering: 0.0
whill_throttle: 0.83
whill_LR_wheel_angular_velo:
- 6.592592592592593
- 6.637037037037038
sim_time: 2.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00021165884447775718
- 0.0026025613014585276
- -0.0009362777558524543
wit_linear_acceleration_xyz:
- 0.04762094210129662
- -0.03099737865717849
- 9.8365294810919
wit_magnetic_field_xyz:
- -0.07547307035637188
- -35.8691292735203
- -31.383768617471166
sim_true_position_xy:
- -127.09034978938182
- 87.25681323205596
sim_true_heading: 1.974466494332436
sim_true_latitude: 34.695786550063666
sim_true_longitude: 137.4186129253859
sim_true_wheel_angular_velo:
- 6.608379283642738
- 6.600516160261313
sim_gnss_error_en:
- 0.06699240140923424
- 0.38117658537876875
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
