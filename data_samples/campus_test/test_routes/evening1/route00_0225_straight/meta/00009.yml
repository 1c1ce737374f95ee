ublox_latitude: 34.6944892
ublox_longitude: 137.4205669
wit_EKF_rpy:
- -0.05764373275951725
- 0.10208623496919045
- 20.26483591950446
whill_local_position_xyz:
- 7.3650296209821775
- 55.64551545719837
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6548317656037688
whill_steering: 0.02
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.125925925925927
- 8.185185185185185
sim_time: 58.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003281457438758906
- 0.0028641223116566725
- 0.026126945815182257
wit_linear_acceleration_xyz:
- -0.028613054436796737
- 0.019906297660395547
- 9.82292977588546
wit_magnetic_field_xyz:
- 40.94618912219433
- -11.821967825388422
- -32.78413442296422
sim_true_position_xy:
- 51.929310149231114
- -56.24541096277317
sim_true_heading: 0.31797479630632575
sim_true_latitude: 34.69449298635153
sim_true_longitude: 137.4205667519778
sim_true_wheel_angular_velo:
- 8.146357990816497
- 8.222373787249524
sim_gnss_error_en:
- 0.013965465128413845
- -0.42255112526840444
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.98
sim_perturbation: ''
