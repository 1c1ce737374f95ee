ublox_latitude: 34.6942774
ublox_longitude: 137.4206744
wit_EKF_rpy:
- 0.06328338104010212
- -0.07842911401545735
- -162.75651259296794
whill_local_position_xyz:
- 39.83605833588766
- 53.81878467491902
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5629149146800412
whill_steering: 0.01
whill_throttle: 0.16
whill_LR_wheel_angular_velo:
- 6.311111111111112
- 6.2592592592592595
sim_time: 76.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0007968855715368284
- 0.0048619556929099415
- 0.03044590572614662
wit_linear_acceleration_xyz:
- -0.3754186899836184
- 0.03948481594848172
- 9.840536940384036
wit_magnetic_field_xyz:
- -22.793980309869003
- -2.8381173784318365
- -31.782024824988724
sim_true_position_xy:
- 62.03193057636419
- -79.18909746160307
sim_true_heading: -2.8370456470756715
sim_true_latitude: 34.69428616477987
sim_true_longitude: 137.42067700941493
sim_true_wheel_angular_velo:
- 6.201281127988807
- 6.296736852893575
sim_gnss_error_en:
- -0.2411682484964064
- -0.9757659085413732
sim_target_speed: 0.0
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.16
sim_perturbation: ''
