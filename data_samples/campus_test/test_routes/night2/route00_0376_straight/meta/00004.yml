ublox_latitude: 34.6948058
ublox_longitude: 137.4206305
wit_EKF_rpy:
- -0.001141873989883385
- 0.31232389104930114
- -69.93295445447966
whill_local_position_xyz:
- 21.667143574336087
- 88.68585503751005
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.12199430134089928
whill_steering: -0.05
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.266666666666667
- 8.125925925925927
sim_time: 95.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0014945483594699894
- -0.0028231260634782964
- -0.009717701953134062
wit_linear_acceleration_xyz:
- -0.02005761020124954
- -0.013195010512046256
- 9.794465029241106
wit_magnetic_field_xyz:
- 16.948776755250336
- 22.911972232100098
- -31.150478603191516
sim_true_position_xy:
- 58.33741017949368
- -20.9921345505621
sim_true_heading: -1.2188302092568692
sim_true_latitude: 34.69481076919615
sim_true_longitude: 137.4206366918582
sim_true_wheel_angular_velo:
- 8.199521330763176
- 8.165163823533215
sim_gnss_error_en:
- -0.5703870273433499
- -0.5555881497699416
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.05
- 0.99
sim_perturbation: ''
