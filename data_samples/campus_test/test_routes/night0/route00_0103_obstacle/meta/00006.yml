ublox_latitude: 34.6941855
ublox_longitude: 137.4206769
wit_EKF_rpy:
- -0.08317419440194337
- 0.18095754073406398
- 15.65231480953537
whill_local_position_xyz:
- 9.631295520104871
- 20.01245698640999
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5915328704605252
whill_steering: 0.03
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.14074074074074
- 8.200000000000001
sim_time: 27.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0002872405289639339
- 0.004230370577725196
- -0.009986272758062026
wit_linear_acceleration_xyz:
- -0.02002508827391751
- -0.025581992419834193
- 9.858472856420045
wit_magnetic_field_xyz:
- 41.190203565142255
- -9.070157800892838
- -31.418166889511696
sim_true_position_xy:
- 62.42674007301249
- -90.5969018248302
sim_true_heading: 0.25247414730222006
sim_true_latitude: 34.69418333151371
sim_true_longitude: 137.42068131747806
sim_true_wheel_angular_velo:
- 8.170309225051364
- 8.142328482839668
sim_gnss_error_en:
- -0.4060443978874047
- 0.24533556729863248
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.98
sim_perturbation: ''
