ublox_latitude: 34.6947456
ublox_longitude: 137.4205344
wit_EKF_rpy:
- 0.07381432531300354
- -0.06484385559649485
- 139.59225736185869
whill_local_position_xyz:
- 37.63135496230778
- 0.5720348592966925
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.5546090766774996
whill_steering: 0.4
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.037037037037037
- 7.192592592592593
sim_time: 32.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002936735442741156
- -0.0021643116150618594
- 0.3764104890180727
wit_linear_acceleration_xyz:
- -0.011070539563867528
- 0.3884281926087618
- 9.853571196312638
wit_magnetic_field_xyz:
- -12.72229996628055
- -29.265803936177782
- -31.49638110678278
sim_true_position_xy:
- 47.72986801702361
- -28.108374971218016
sim_true_heading: 2.435141315643029
sim_true_latitude: 34.694746621906006
sim_true_longitude: 137.4205209212205
sim_true_wheel_angular_velo:
- 6.009614760523058
- 7.23039498921919
sim_gnss_error_en:
- 1.2331298988002946
- -0.10824121958032304
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.4
- 0.81
sim_perturbation: ''
