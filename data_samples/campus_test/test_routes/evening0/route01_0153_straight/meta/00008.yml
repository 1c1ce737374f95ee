ublox_latitude: 34.6946625
ublox_longitude: 137.4205451
wit_EKF_rpy:
- 0.11325114574852922
- -0.17160217661298763
- -164.55796321313932
whill_local_position_xyz:
- 39.04987731232065
- 8.835289409494363
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5269360223356174
whill_steering: 0.06
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.177777777777779
- 8.28888888888889
sim_time: 40.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002886936249754095
- -0.0028639034890470807
- 0.04954334730135431
wit_linear_acceleration_xyz:
- 0.018274132876639718
- 0.08353108725469874
- 9.811309917554503
wit_magnetic_field_xyz:
- -22.7333319801169
- -3.645325882664185
- -31.11145195318472
sim_true_position_xy:
- 48.89679191789047
- -36.40505157835564
sim_true_heading: -2.8757812123989726
sim_true_latitude: 34.694671833218415
sim_true_longitude: 137.4205336564853
sim_true_wheel_angular_velo:
- 8.156943262722889
- 8.325655336018547
sim_gnss_error_en:
- 1.0474900700561132
- -1.0350815351454794
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.06
- 1.0
sim_perturbation: ''
