ublox_latitude: 34.6946557
ublox_longitude: 137.4205537
wit_EKF_rpy:
- 0.015860537421347937
- -0.17112440517843824
- -161.5268795155466
whill_local_position_xyz:
- 39.07101681731853
- 10.072909550232485
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5792414912887982
whill_steering: 0.02
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.200000000000001
- 8.266666666666667
sim_time: 41.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0033815183917766884
- -0.004000791695614675
- 0.04279367280720981
wit_linear_acceleration_xyz:
- -0.003994575461118449
- 0.058555360424104475
- 9.823157239198022
wit_magnetic_field_xyz:
- -22.694300347798574
- -2.243026643552384
- -31.046345145124423
sim_true_position_xy:
- 49.25378024830673
- -37.590122343126495
sim_true_heading: -2.823452892275519
sim_true_latitude: 34.69466115063204
sim_true_longitude: 137.42053755256427
sim_true_wheel_angular_velo:
- 8.166291697965692
- 8.309252730602923
sim_gnss_error_en:
- 1.4776566746247382
- -0.6018383910038694
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.98
sim_perturbation: ''
