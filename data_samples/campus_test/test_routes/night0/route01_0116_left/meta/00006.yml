ublox_latitude: 34.6947624
ublox_longitude: 137.4205417
wit_EKF_rpy:
- 0.22324209648612847
- 0.012255456486112168
- 112.45845469303428
whill_local_position_xyz:
- 35.886872945404114
- -0.04661202506825018
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.05113852008226799
whill_steering: 0.2
whill_throttle: 0.8
whill_LR_wheel_angular_velo:
- 6.57037037037037
- 6.985185185185186
sim_time: 30.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0009598528450680671
- -0.0011042098625837925
- 0.10015889119855398
wit_linear_acceleration_xyz:
- -0.013216001904053188
- 0.13879797758010615
- 9.840550748301563
wit_magnetic_field_xyz:
- 0.6057965658841822
- -36.02953526860749
- -31.653383594164325
sim_true_position_xy:
- 49.41533189225223
- -27.021092768808597
sim_true_heading: 1.9353951934790121
sim_true_latitude: 34.69475642290083
sim_true_longitude: 137.42053931634644
sim_true_wheel_angular_velo:
- 6.56985065231262
- 6.895943532550173
sim_gnss_error_en:
- 0.22000566351529474
- 0.6595719479878129
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.2
- 0.8
sim_perturbation: ''
