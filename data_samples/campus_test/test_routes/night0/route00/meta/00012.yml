ublox_latitude: 34.6957872
ublox_longitude: 137.4186042
wit_EKF_rpy:
- -0.1798647150669693
- 0.3708212620694293
- 113.21299271790382
whill_local_position_xyz:
- 2.1300435495145167
- -0.005517876821327012
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.0058235512761233635
whill_steering: 0.01
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.881481481481481
- 6.955555555555556
sim_time: 3.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0003016281862148679
- 0.0035683270025369308
- -0.000901569729864563
wit_linear_acceleration_xyz:
- 0.02511710663982485
- -0.03254515532152767
- 9.853223986659255
wit_magnetic_field_xyz:
- 0.1773664713216973
- -35.61104435431509
- -31.169014833247022
sim_true_position_xy:
- -127.79014066745684
- 86.95867193133346
sim_true_heading: 1.9727178612411116
sim_true_latitude: 34.695783862445424
sim_true_longitude: 137.41860528785526
sim_true_wheel_angular_velo:
- 6.901996411556843
- 6.90345933132916
sim_gnss_error_en:
- -0.10258052001445747
- 0.36961870514765205
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
