ublox_latitude: 34.6940968
ublox_longitude: 137.4207242
wit_EKF_rpy:
- 0.05149556762460795
- 0.03264152454753686
- 22.23038112901543
whill_local_position_xyz:
- 10.24236485871032
- 10.817077550117423
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6776845943466325
whill_steering: -0.05
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.25925925925926
- 8.22962962962963
sim_time: 19.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -6.107028071605791e-05
- -0.0014408229801492016
- -0.009958586990889655
wit_linear_acceleration_xyz:
- -0.005595988604228273
- -0.004201324403035964
- 9.822652878019108
wit_magnetic_field_xyz:
- 41.145007753632584
- -13.27499383511926
- -31.963060865749743
sim_true_position_xy:
- 65.13778769516125
- -99.36293466023918
sim_true_heading: 0.34058423063545895
sim_true_latitude: 34.694104311792664
sim_true_longitude: 137.42071090483034
sim_true_wheel_angular_velo:
- 8.261050447730694
- 8.216482594408399
sim_gnss_error_en:
- 1.219821205685115
- -0.8320808355259302
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.05
- 0.99
sim_perturbation: ''
