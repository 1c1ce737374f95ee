ublox_latitude: 34.6939681
ublox_longitude: 137.4206516
wit_EKF_rpy:
- 0.07528638146587073
- 0.2622749089473845
- 103.2961964403615
whill_local_position_xyz:
- 51.6083410026272
- 87.55196199955627
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.07892262652221856
whill_steering: 0.0
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.414814814814815
- 8.244444444444445
sim_time: 112.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0023292109472948324
- 0.00259904298901845
- -0.03459755520205702
wit_linear_acceleration_xyz:
- -0.03365274461994844
- -0.03036786306259203
- 9.778899133227728
wit_magnetic_field_xyz:
- 6.542426872526738
- -35.75981131043729
- -32.537381660256266
sim_true_position_xy:
- 59.81662386704057
- -114.8307159855641
sim_true_heading: 1.7834707891091774
sim_true_latitude: 34.69396488106634
sim_true_longitude: 137.4206528292874
sim_true_wheel_angular_velo:
- 8.344855871514069
- 8.241212241724206
sim_gnss_error_en:
- -0.11645625339352153
- 0.35300972071756137
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 1.0
sim_perturbation: ''
