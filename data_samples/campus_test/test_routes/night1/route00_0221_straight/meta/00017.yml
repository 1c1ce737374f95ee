ublox_latitude: 34.694518
ublox_longitude: 137.4205491
wit_EKF_rpy:
- -0.00967077547185811
- 0.11021938953575122
- 15.670728426241878
whill_local_position_xyz:
- 7.35249979365557
- 59.970656564976494
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6184647153684435
whill_steering: -0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.266666666666667
- 8.251851851851852
sim_time: 59.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002312328752343263
- 0.002250824342542749
- -0.025507173356733127
wit_linear_acceleration_xyz:
- -0.00779125482862548
- -0.032370320495651764
- 9.826079098684652
wit_magnetic_field_xyz:
- 41.040805361555556
- -9.793694089732133
- -32.68402739500984
sim_true_position_xy:
- 50.67951172022505
- -52.360958743436576
sim_true_heading: 0.28899980495104005
sim_true_latitude: 34.694528001986406
sim_true_longitude: 137.42055311201932
sim_true_wheel_angular_velo:
- 8.283546244629212
- 8.207428661623814
sim_gnss_error_en:
- -0.36764330293262537
- -1.1140385544228921
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.99
sim_perturbation: ''
