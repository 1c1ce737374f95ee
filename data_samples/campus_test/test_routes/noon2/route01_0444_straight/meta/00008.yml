ublox_latitude: 34.6939616
ublox_longitude: 137.4206596
wit_EKF_rpy:
- 0.02490592805207185
- -0.13352182883722047
- 103.9311422163352
whill_local_position_xyz:
- 52.038845463037944
- 87.02319865951031
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.06627844558100171
whill_steering: -0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.42962962962963
- 8.192592592592593
sim_time: 113.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0003031209548724182
- -0.0026161422366054988
- -0.05287044652704119
wit_linear_acceleration_xyz:
- 0.022811248897530917
- -0.06161160384226136
- 9.788555243574196
wit_magnetic_field_xyz:
- 5.466240042603066
- -36.24057961540639
- -32.28696614364306
sim_true_position_xy:
- 60.14715278444393
- -114.77164365927163
sim_true_heading: 1.8056033475318554
sim_true_latitude: 34.69396541354199
sim_true_longitude: 137.4206564366326
sim_true_wheel_angular_velo:
- 8.387754494528188
- 8.219403886483937
sim_gnss_error_en:
- 0.2902581395537876
- -0.4280229867916393
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.99
sim_perturbation: ''
