ublox_latitude: 34.6957955
ublox_longitude: 137.4186006
wit_EKF_rpy:
- 0.15086233580043176
- 0.05856050467669675
- 115.25766668254137
whill_local_position_xyz:
- 2.974452739456873
- 0.008547316160551589
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.008963276507687634
whill_steering: 0.08
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.133333333333334
- 7.2
sim_time: 3.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0008654492094209987
- -0.004463175761873491
- 0.012464115696815397
wit_linear_acceleration_xyz:
- -0.010000577395463986
- 0.042009408649472016
- 9.784558634635005
wit_magnetic_field_xyz:
- -0.9788499413529985
- -35.84018027343962
- -32.580283946495754
sim_true_position_xy:
- -128.56060426447297
- 86.61277282015503
sim_true_heading: 1.9863921039881332
sim_true_latitude: 34.69578074431524
sim_true_longitude: 137.41859687900467
sim_true_wheel_angular_velo:
- 7.14833138858627
- 7.196865013707791
sim_gnss_error_en:
- 0.3375620146962734
- 1.6408119467556355
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
