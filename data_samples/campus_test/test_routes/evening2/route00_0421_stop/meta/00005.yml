ublox_latitude: 34.6948558
ublox_longitude: 137.4207931
wit_EKF_rpy:
- 0.17132986535981864
- 0.054591334979998275
- -71.21945388780851
whill_local_position_xyz:
- 36.613189991556105
- 89.22033537137686
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.08789166548432376
whill_steering: 0.0
whill_throttle: 0.0
whill_LR_wheel_angular_velo:
- 0.9851851851851853
- 1.0148148148148148
sim_time: 106.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0011035134044962828
- -0.001048660787105474
- -0.0014572818094358599
wit_linear_acceleration_xyz:
- -0.2537910699097954
- 0.029582289556048063
- 9.809608718226082
wit_magnetic_field_xyz:
- 16.0516854850318
- 22.882416669207114
- -30.79501120399911
sim_true_position_xy:
- 72.5148902644495
- -16.435705753417643
sim_true_heading: -1.243904704276234
sim_true_latitude: 34.69485184125021
sim_true_longitude: 137.42079142462615
sim_true_wheel_angular_velo:
- 0.9990066852468403
- 1.0050464847868334
sim_gnss_error_en:
- 0.1541545150102539
- 0.4391966832703446
sim_target_speed: 0.0
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.0
sim_perturbation: ''
