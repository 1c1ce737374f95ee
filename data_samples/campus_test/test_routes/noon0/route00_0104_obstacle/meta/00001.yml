ublox_latitude: 34.6941712
ublox_longitude: 137.4206911
wit_EKF_rpy:
- 0.17267239427167627
- 0.12966240893928496
- 18.397912128819172
whill_local_position_xyz:
- 9.682129618371208
- 18.574259742071643
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6420486794744626
whill_steering: 0.01
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.237037037037037
- 8.222222222222223
sim_time: 26.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0006316082352977822
- 0.0008750143556802753
- -0.004056883876929457
wit_linear_acceleration_xyz:
- -0.033325141357872956
- 0.024048707509474264
- 9.815969307361655
wit_magnetic_field_xyz:
- 41.13239404498493
- -10.670667567039235
- -32.13972571195031
sim_true_position_xy:
- 62.8443322941508
- -91.90595334940491
sim_true_heading: 0.3009370053606246
sim_true_latitude: 34.69417153131965
sim_true_longitude: 137.42068587492895
sim_true_wheel_angular_velo:
- 8.249526420031476
- 8.229743768174966
sim_gnss_error_en:
- 0.48091640731033786
- -0.03963314468759465
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.98
sim_perturbation: ''
