ublox_latitude: 34.695782
ublox_longitude: 137.4186203
wit_EKF_rpy:
- 0.1722706097187175
- 0.39565569832351744
- 113.62039358000169
whill_local_position_xyz:
- 0.013555554992219996
- 3.440580289653317e-06
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0004979107159225921
whill_steering: 0.01
whill_throttle: 0.4
whill_LR_wheel_angular_velo:
- 0.5703703703703704
- 0.5777777777777778
sim_time: 0.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0010427236730797683
- -0.004672171561174665
- 0.004172839218788369
wit_linear_acceleration_xyz:
- 0.24336103432817693
- 0.02982096776132507
- 9.810838639809138
wit_magnetic_field_xyz:
- 0.186152560970425
- -35.03136263979809
- -32.44690431369487
sim_true_position_xy:
- -125.86977677965687
- 87.78154786703611
sim_true_heading: 1.978447602479621
sim_true_latitude: 34.695791280322844
sim_true_longitude: 137.41862624674275
sim_true_wheel_angular_velo:
- 0.5624801330824671
- 0.5733844329160529
sim_gnss_error_en:
- -0.547584634052093
- -1.0321841792504913
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
