ublox_latitude: 34.6958042
ublox_longitude: 137.418623
wit_EKF_rpy:
- 0.13523516877683533
- -0.05811889274508831
- 113.21770330744467
whill_local_position_xyz:
- 1.1245272167730767
- 0.0010204592470100919
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.002385249085783416
whill_steering: 0.01
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.45925925925926
- 6.6000000000000005
sim_time: 2.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00266546809689114
- -0.0026493785556102743
- 0.0061644721400663125
wit_linear_acceleration_xyz:
- 0.14330623586750826
- 0.03089943166541506
- 9.831629786520136
wit_magnetic_field_xyz:
- 0.07266627966399847
- -36.07547822120367
- -31.48336374408463
sim_true_position_xy:
- -126.87414784917378
- 87.34742189549756
sim_true_heading: 1.9801991299303303
sim_true_latitude: 34.69578736686295
sim_true_longitude: 137.41861528501818
sim_true_wheel_angular_velo:
- 6.555999639634275
- 6.584229126397405
sim_gnss_error_en:
- 0.7103676720317521
- 1.8678227303342523
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
