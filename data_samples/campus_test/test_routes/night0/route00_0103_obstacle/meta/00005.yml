ublox_latitude: 34.6941813
ublox_longitude: 137.4206778
wit_EKF_rpy:
- -0.23779673424684059
- -0.12810662310252013
- 15.889249010988674
whill_local_position_xyz:
- 9.638166811196548
- 19.706756627562505
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.595593954706752
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.103703703703705
- 8.133333333333333
sim_time: 27.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00048123869265765523
- 0.002882577298713893
- -0.024345626790848122
wit_linear_acceleration_xyz:
- -0.0002132381317099868
- -0.06953290284610984
- 9.843432815283569
wit_magnetic_field_xyz:
- 41.48139166276793
- -9.16473719189955
- -31.69844321226594
sim_true_position_xy:
- 62.50341962486996
- -90.89212280707356
sim_true_heading: 0.25638875061071476
sim_true_latitude: 34.69418067030184
sim_true_longitude: 137.4206821543271
sim_true_wheel_angular_velo:
- 8.145658016263145
- 8.070132723072808
sim_gnss_error_en:
- -0.395358018221171
- 0.06812594891176985
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
