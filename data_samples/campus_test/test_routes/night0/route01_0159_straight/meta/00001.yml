ublox_latitude: 34.6946816
ublox_longitude: 137.4205339
wit_EKF_rpy:
- 0.1049312862742262
- 0.5103289348462531
- -163.62994807292975
whill_local_position_xyz:
- 39.29481342499842
- 8.395775743594054
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5275302233899386
whill_steering: 0.09
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.185185185185185
- 8.555555555555555
sim_time: 40.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0004206129077900912
- 0.0006274537037296998
- 0.0755253706012677
wit_linear_acceleration_xyz:
- -0.042982442078184455
- 0.11046761749592185
- 9.815337531645255
wit_magnetic_field_xyz:
- -23.382568663027765
- -3.6822833184587123
- -30.594400494916847
sim_true_position_xy:
- 48.77914371529705
- -36.045333519695745
sim_true_heading: -2.8709618430290336
sim_true_latitude: 34.69467507582623
sim_true_longitude: 137.4205323725011
sim_true_wheel_angular_velo:
- 8.198307201923962
- 8.434649305246648
sim_gnss_error_en:
- 0.13673873213478152
- 0.7215080036890577
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.09
- 0.99
sim_perturbation: ''
