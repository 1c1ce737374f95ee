ublox_latitude: 34.6957898
ublox_longitude: 137.4186068
wit_EKF_rpy:
- -0.11657269572131336
- -0.3607453855865159
- 113.01104613716925
whill_local_position_xyz:
- 1.9027883356479767
- -0.01754913684123965
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.013401458460624242
whill_steering: 0.0
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.955555555555556
- 6.992592592592593
sim_time: 2.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0006607141560352465
- 0.0017338941951157733
- -0.002169208263957537
wit_linear_acceleration_xyz:
- 0.062082373133551604
- -0.020512812497626785
- 9.86014995486887
wit_magnetic_field_xyz:
- 0.5998476390973703
- -35.55660068031253
- -33.26403968536288
sim_true_position_xy:
- -127.58797156656613
- 87.0583866564276
sim_true_heading: 1.9654880446137284
sim_true_latitude: 34.695784761327744
sim_true_longitude: 137.4186074943305
sim_true_wheel_angular_velo:
- 6.972707418396446
- 6.972729360181475
sim_gnss_error_en:
- -0.06026071196431733
- 0.5609485577958239
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
