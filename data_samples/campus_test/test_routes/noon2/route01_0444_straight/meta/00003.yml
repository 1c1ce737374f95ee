ublox_latitude: 34.6939704
ublox_longitude: 137.4206802
wit_EKF_rpy:
- 0.025594637693079406
- -0.24197088880360515
- 107.36771239670128
whill_local_position_xyz:
- 50.483029761963714
- 87.07481422550805
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.009017277982389103
whill_steering: -0.07
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.348148148148148
- 8.244444444444445
sim_time: 111.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0003206672996264725
- -0.0019018133449831285
- -0.009361981039309804
wit_linear_acceleration_xyz:
- 0.007994599700901555
- -0.007115608819233675
- 9.785895471878193
wit_magnetic_field_xyz:
- 3.5660324650932096
- -35.176558807897855
- -32.365968696673995
sim_true_position_xy:
- 61.64623212407915
- -114.35995273726598
sim_true_heading: 1.8629829184716922
sim_true_latitude: 34.69396912455377
sim_true_longitude: 137.42067279738046
sim_true_wheel_angular_velo:
- 8.304979827658087
- 8.270604841268035
sim_gnss_error_en:
- 0.6797944331255236
- 0.14089448704231422
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.07
- 0.99
sim_perturbation: ''
