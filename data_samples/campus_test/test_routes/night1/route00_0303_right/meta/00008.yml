ublox_latitude: 34.6947139
ublox_longitude: 137.4204773
wit_EKF_rpy:
- -0.15032788355150942
- 0.12619953583684917
- 8.88958622905749
whill_local_position_xyz:
- 6.228607502710951
- 82.55913857319847
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.495195576643033
whill_steering: -0.25
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.540740740740741
- 8.088888888888889
sim_time: 77.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0013184803263138016
- 0.0021649095122206496
- -0.16078339037320846
wit_linear_acceleration_xyz:
- 0.0005042095194220273
- -0.22533175500471347
- 9.86013271569725
wit_magnetic_field_xyz:
- 41.5387535673208
- -6.255589268812956
- -32.33359536816623
sim_true_position_xy:
- 44.16085775491827
- -30.737433516270958
sim_true_heading: 0.1689213611397764
sim_true_latitude: 34.69472292297545
sim_true_longitude: 137.4204819690965
sim_true_wheel_angular_velo:
- 8.558781078284882
- 8.04308186227289
sim_gnss_error_en:
- -0.424449571744403
- -1.004262770319662
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.25
- 1.0
sim_perturbation: ''
