ublox_latitude: 34.694275
ublox_longitude: 137.4206718
wit_EKF_rpy:
- -0.07362644809332584
- 0.2288658966163092
- -163.94166033405045
whill_local_position_xyz:
- 39.503430273511235
- 53.28069595397442
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5625507296229344
whill_steering: 0.0
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.214814814814815
- 8.207407407407407
sim_time: 76.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003753282303256812
- 0.0005552923248461818
- 0.005688630425826311
wit_linear_acceleration_xyz:
- -0.005926137522345513
- -0.004207307105998802
- 9.828411302750302
wit_magnetic_field_xyz:
- -22.6924467933876
- -3.2648948220222103
- -30.470236862981228
sim_true_position_xy:
- 62.012859777957836
- -79.06394886924271
sim_true_heading: -2.8439257697598146
sim_true_latitude: 34.694287292906566
sim_true_longitude: 137.42067680128764
sim_true_wheel_angular_velo:
- 8.2003999152209
- 8.225882961107828
sim_gnss_error_en:
- -0.46009648402778097
- -1.36720633306375
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.98
sim_perturbation: ''
