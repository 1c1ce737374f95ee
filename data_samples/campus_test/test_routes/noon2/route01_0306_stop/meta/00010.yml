ublox_latitude: 34.6942594
ublox_longitude: 137.4206984
wit_EKF_rpy:
- 0.1651530212311995
- -0.09143291656965506
- -161.8961111146863
whill_local_position_xyz:
- 39.534766474380284
- 55.465836167818814
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5570071665697491
whill_steering: 0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 7.525925925925926
- 7.548148148148148
sim_time: 79.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00039140450906538347
- -0.0028802949526309995
- 0.024882124129632133
wit_linear_acceleration_xyz:
- 0.2267167167780556
- 0.05723098675633148
- 9.779091617181862
wit_magnetic_field_xyz:
- -21.92315693834182
- -2.117956709098075
- -31.730447323673626
sim_true_position_xy:
- 62.61691687330379
- -80.99014431614759
sim_true_heading: -2.849487446141645
sim_true_latitude: 34.69426992958801
sim_true_longitude: 137.4206833937552
sim_true_wheel_angular_velo:
- 7.485187316451615
- 7.566999303041563
sim_gnss_error_en:
- 1.3752920833835678
- -1.1646174511149592
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.99
sim_perturbation: ''
