ublox_latitude: 34.6942822
ublox_longitude: 137.4206761
wit_EKF_rpy:
- -0.13296708357886283
- 0.17156088596043326
- -164.28861942636556
whill_local_position_xyz:
- 39.40374102475833
- 53.38951642463643
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5484461816702337
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.200000000000001
- 8.296296296296296
sim_time: 78.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0021529450858433375
- 0.0021079005844087703
- -0.0007564396995631082
wit_linear_acceleration_xyz:
- 0.01508775456650161
- -0.026869527228724824
- 9.804127932546324
wit_magnetic_field_xyz:
- -22.496369326818176
- -4.467949473279045
- -30.84024166735851
sim_true_position_xy:
- 61.923337228967476
- -78.8454097701905
sim_true_heading: -2.862886257399634
sim_true_latitude: 34.6942892628865
sim_true_longitude: 137.42067582426472
sim_true_wheel_angular_velo:
- 8.22929041677955
- 8.222562730078693
sim_gnss_error_en:
- 0.021424935669359324
- -0.7861554378246747
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
