ublox_latitude: 34.6941458
ublox_longitude: 137.4206968
wit_EKF_rpy:
- -0.2166599838108733
- -0.07506592269851346
- 17.859812539140737
whill_local_position_xyz:
- 9.947878354353765
- 15.449239569563646
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6319630219356953
whill_steering: 0.04
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.133333333333333
- 8.348148148148148
sim_time: 23.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0003388727534609689
- 0.0017477774769828214
- 0.04066263783923515
wit_linear_acceleration_xyz:
- -0.042640070309014746
- 0.014114981689314514
- 9.857962898042219
wit_magnetic_field_xyz:
- 41.25749091852913
- -10.611422668628956
- -31.36545531877802
sim_true_position_xy:
- 63.780292978872986
- -94.95594168863714
sim_true_heading: 0.29295624990383207
sim_true_latitude: 34.694144037785925
sim_true_longitude: 137.42069608965284
sim_true_wheel_angular_velo:
- 8.162299691943252
- 8.291747735856264
sim_gnss_error_en:
- 0.06306804268103733
- 0.19451563214775092
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.97
sim_perturbation: ''
