ublox_latitude: 34.6939708
ublox_longitude: 137.4206572
wit_EKF_rpy:
- 0.15752072587673235
- -0.27590534156644797
- 103.88885804258906
whill_local_position_xyz:
- 51.29712310083753
- 87.57517269188935
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.06953308162200662
whill_steering: -0.01
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.422222222222222
- 8.185185185185185
sim_time: 112.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003210750229842242
- 0.0016123263357848807
- -0.04542328998831294
wit_linear_acceleration_xyz:
- 0.013781687936316695
- -0.029654533368957525
- 9.784010658831134
wit_magnetic_field_xyz:
- 6.356752859835413
- -35.46910262306605
- -32.12632630751887
sim_true_position_xy:
- 60.119952835473605
- -114.76379164682216
sim_true_heading: 1.7929143571191783
sim_true_latitude: 34.6939654843239
sim_true_longitude: 137.42065613977718
sim_true_wheel_angular_velo:
- 8.342541485843741
- 8.201865493333875
sim_gnss_error_en:
- 0.10011650637988828
- 0.5933612476474386
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 1.0
sim_perturbation: ''
