ublox_latitude: 34.6946715
ublox_longitude: 137.4205318
wit_EKF_rpy:
- 0.04230495014389285
- 0.22257712284178258
- -164.5762801120549
whill_local_position_xyz:
- 38.91659364449159
- 7.6808292087474745
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.4919684492613092
whill_steering: 0.08
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.237037037037037
- 8.333333333333334
sim_time: 41.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002833862150385341
- -0.0027296619113192566
- 0.04092640150450364
wit_linear_acceleration_xyz:
- -0.026936039198015717
- 0.05666674589143099
- 9.794041487157143
wit_magnetic_field_xyz:
- -23.88313965405606
- -3.927335176675789
- -31.711083727383038
sim_true_position_xy:
- 48.6744880003299
- -35.545597580380985
sim_true_heading: -2.899202161356679
sim_true_latitude: 34.694679580594936
sim_true_longitude: 137.42053123032395
sim_true_wheel_angular_velo:
- 8.2530865960734
- 8.386710397143334
sim_gnss_error_en:
- 0.055468414993617175
- -0.8959348057955566
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.08
- 0.99
sim_perturbation: ''
