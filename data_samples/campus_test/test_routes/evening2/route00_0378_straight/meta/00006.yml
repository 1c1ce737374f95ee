ublox_latitude: 34.6948295
ublox_longitude: 137.420659
wit_EKF_rpy:
- 0.18302094928151164
- -0.17764484943726375
- -72.19168819067026
whill_local_position_xyz:
- 24.934868861128937
- 88.40799944926121
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.07172706021531305
whill_steering: -0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.251851851851852
- 8.281481481481482
sim_time: 96.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0003202218818676515
- 0.00035793746419569643
- -0.029003830661788896
wit_linear_acceleration_xyz:
- 0.008188558014031089
- -0.0007991640086395246
- 9.808305121324196
wit_magnetic_field_xyz:
- 15.796883947146851
- 21.69262596350468
- -30.8666112316264
sim_true_position_xy:
- 61.283976176977305
- -20.016457115858106
sim_true_heading: -1.2597297937369818
sim_true_latitude: 34.69481956406115
sim_true_longitude: 137.42066885061706
sim_true_wheel_angular_velo:
- 8.345320601967476
- 8.262427545298165
sim_gnss_error_en:
- -0.9027335183762765
- 1.1000204521469288
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.99
sim_perturbation: ''
