ublox_latitude: 34.6939631
ublox_longitude: 137.4206276
wit_EKF_rpy:
- -0.07113988417756209
- 0.14174664720951546
- 100.72741040654724
whill_local_position_xyz:
- 56.21285086742977
- 86.04651157382919
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.16511080594141322
whill_steering: 0.06
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.207407407407407
- 8.281481481481482
sim_time: 117.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0025674313564676894
- -0.001773262662203879
- 0.006008970771561833
wit_linear_acceleration_xyz:
- -0.001988786065668929
- -0.004232004626932394
- 9.786366878096937
wit_magnetic_field_xyz:
- 7.821986719540593
- -35.34918960466193
- -31.840485880900026
sim_true_position_xy:
- 57.67197245567605
- -115.33078602707022
sim_true_heading: 1.744219622558827
sim_true_latitude: 34.69396037341354
sim_true_longitude: 137.42062942286287
sim_true_wheel_angular_velo:
- 8.225485949785801
- 8.251181874931001
sim_gnss_error_en:
- -0.16304681569907023
- 0.30570298389412925
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.06
- 0.99
sim_perturbation: ''
