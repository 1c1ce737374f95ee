ublox_latitude: 34.6948276
ublox_longitude: 137.4206936
wit_EKF_rpy:
- 0.23649964653255284
- 0.38164557436163465
- -73.53936553551185
whill_local_position_xyz:
- 25.20791661207698
- 89.5088112606189
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.10404501464987022
whill_steering: -0.01
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.074074074074074
- 8.051851851851852
sim_time: 96.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0003846192600473875
- -0.0023087504043512275
- -0.010041678454778028
wit_linear_acceleration_xyz:
- -0.009852458353537959
- 0.029803931976355412
- 9.819361325211498
wit_magnetic_field_xyz:
- 15.012320728999649
- 22.052377849974757
- -31.776912780120963
sim_true_position_xy:
- 62.36847622452424
- -19.673147055773242
sim_true_heading: -1.262326776836406
sim_true_latitude: 34.69482265869132
sim_true_longitude: 137.42068068682818
sim_true_wheel_angular_velo:
- 8.066464184237862
- 8.03742170409881
sim_gnss_error_en:
- 1.1821463312344582
- 0.543386000985038
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.97
sim_perturbation: ''
