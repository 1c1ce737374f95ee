ublox_latitude: 34.6942819
ublox_longitude: 137.4206701
wit_EKF_rpy:
- -0.095370348258576
- 0.06995033172508618
- -164.25121667574712
whill_local_position_xyz:
- 39.48938473461101
- 52.04313821307097
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5576706169344618
whill_steering: 0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.311111111111112
- 8.274074074074074
sim_time: 75.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003225787379829044
- -0.0011911214375207265
- -0.002130548253455943
wit_linear_acceleration_xyz:
- 0.010213338712109991
- -0.01763503117198408
- 9.836365743943926
wit_magnetic_field_xyz:
- -23.003763463725658
- -3.4961125076067376
- -30.689746197532717
sim_true_position_xy:
- 61.65298897810649
- -77.87788845480837
sim_true_heading: -2.8486782082726996
sim_true_latitude: 34.69429798441921
sim_true_longitude: 137.42067287378524
sim_true_wheel_angular_velo:
- 8.305564198740212
- 8.303060250029173
sim_gnss_error_en:
- -0.2563733216059788
- -1.78963786934573
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.99
sim_perturbation: ''
