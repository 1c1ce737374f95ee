ublox_latitude: 34.695784
ublox_longitude: 137.4185917
wit_EKF_rpy:
- -0.06411335530316863
- 0.4339839293885133
- 113.59205925035559
whill_local_position_xyz:
- 2.966378691854547
- -0.03000795787401817
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.004310786788925754
whill_steering: 0.13
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.111111111111112
- 7.2592592592592595
sim_time: 3.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0011216858357107839
- 0.00045206051484070805
- 0.0309606533852424
wit_linear_acceleration_xyz:
- 0.014135507172903907
- 0.023733881755193986
- 9.86895687923171
wit_magnetic_field_xyz:
- -0.18350440995570838
- -35.731274291410315
- -32.835005094861636
sim_true_position_xy:
- -128.5670070997529
- 86.64841715772617
sim_true_heading: 1.974899509526094
sim_true_latitude: 34.695781065622704
sim_true_longitude: 137.41859680911813
sim_true_wheel_angular_velo:
- 7.103517451881396
- 7.213344914133821
sim_gnss_error_en:
- -0.470973878152538
- 0.3298732501412309
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
