ublox_latitude: 34.6942647
ublox_longitude: 137.4206763
wit_EKF_rpy:
- -0.11603383154834966
- -0.26619988219126045
- -163.61752152467196
whill_local_position_xyz:
- 39.43198668335607
- 54.938860346212174
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5605155697090018
whill_steering: 0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.155555555555555
- 8.362962962962964
sim_time: 79.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0020489118911448706
- 0.0022619874377184067
- 0.022000451209142274
wit_linear_acceleration_xyz:
- 0.023238090078731066
- 0.004242459425788396
- 9.784602179168628
wit_magnetic_field_xyz:
- -22.903955358928457
- -3.0067010903455063
- -31.455135827628286
sim_true_position_xy:
- 62.35433549609807
- -80.32904315599836
sim_true_heading: -2.850955238362079
sim_true_latitude: 34.69427588896074
sim_true_longitude: 137.42068052802136
sim_true_wheel_angular_velo:
- 8.21551573746526
- 8.2784892825641
sim_gnss_error_en:
- -0.38735926373759616
- -1.2391030414193938
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.99
sim_perturbation: ''
