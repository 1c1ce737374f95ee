ublox_latitude: 34.6948545
ublox_longitude: 137.4207946
wit_EKF_rpy:
- -0.0012972724236114004
- 0.23445255121447395
- -71.2963209414869
whill_local_position_xyz:
- 36.501587591765954
- 89.2105821637657
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.08646399152617355
whill_steering: 0.0
whill_throttle: 0.0
whill_LR_wheel_angular_velo:
- 2.2666666666666666
- 2.325925925925926
sim_time: 106.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0010791911183721165
- -0.0004099429089802378
- 0.0004844697656316763
wit_linear_acceleration_xyz:
- -0.617922279647302
- 0.0010198462816512193
- 9.810503990746627
wit_magnetic_field_xyz:
- 16.533808771410836
- 22.308147437683242
- -30.624675067146892
sim_true_position_xy:
- 72.40375038330848
- -16.473297079409807
sim_true_heading: -1.2453780105738634
sim_true_latitude: 34.694851502399054
sim_true_longitude: 137.42079021164665
sim_true_wheel_angular_velo:
- 2.2986902975937356
- 2.312587730721085
sim_gnss_error_en:
- 0.39779506136558324
- 0.329731907170176
sim_target_speed: 0.0
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.0
sim_perturbation: ''
