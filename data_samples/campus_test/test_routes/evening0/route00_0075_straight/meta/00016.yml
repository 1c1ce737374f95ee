ublox_latitude: 34.6941309
ublox_longitude: 137.4207107
wit_EKF_rpy:
- -0.04886359241591408
- 0.009066124235930482
- 18.339771739585387
whill_local_position_xyz:
- 10.024605954903423
- 14.52221533397286
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.605924898687379
whill_steering: 0.05
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.207407407407407
- 8.303703703703704
sim_time: 22.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002523299340906396
- -0.0008639233201744566
- 0.028269567629598855
wit_linear_acceleration_xyz:
- 0.009560700840586583
- 0.02573733125417882
- 9.798225753081153
wit_magnetic_field_xyz:
- 41.454706798104056
- -10.713932711807773
- -31.509661606960034
sim_true_position_xy:
- 64.06699423312801
- -95.8085595670276
sim_true_heading: 0.2692617049204724
sim_true_latitude: 34.69413635202417
sim_true_longitude: 137.42069921860764
sim_true_wheel_angular_velo:
- 8.221022618472773
- 8.303508235630416
sim_gnss_error_en:
- 1.053992544558038
- -0.6017285164595105
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.05
- 0.99
sim_perturbation: ''
