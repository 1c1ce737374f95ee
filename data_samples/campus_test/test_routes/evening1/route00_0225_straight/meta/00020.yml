ublox_latitude: 34.6945137
ublox_longitude: 137.4205596
wit_EKF_rpy:
- -0.13244176063747828
- -0.024591063005224647
- 18.787639452325948
whill_local_position_xyz:
- 7.073969784562723
- 58.99663864191985
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.628664695089229
whill_steering: -0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.200000000000001
- 8.081481481481482
sim_time: 61.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.004617813979636701
- 0.0034848678970516634
- -0.025220634461961718
wit_linear_acceleration_xyz:
- 0.004216498317312054
- -0.055691249116111445
- 9.824174643874493
wit_magnetic_field_xyz:
- 41.16807769797971
- -10.87801610234619
- -32.565553886135696
sim_true_position_xy:
- 50.86664679367605
- -53.042973768513704
sim_true_heading: 0.29163090886543186
sim_true_latitude: 34.694521854097076
sim_true_longitude: 137.42055515435504
sim_true_wheel_angular_velo:
- 8.201640933893243
- 8.111490796677709
sim_gnss_error_en:
- 0.4107455071015339
- -0.9032979471700481
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.99
sim_perturbation: ''
