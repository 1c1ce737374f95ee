ublox_latitude: 34.6948371
ublox_longitude: 137.4206937
wit_EKF_rpy:
- 0.10002459518326967
- 0.13725003753800447
- -72.6154668811155
whill_local_position_xyz:
- 27.711549913215826
- 88.5750073328143
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.06409584280794935
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.14074074074074
- 8.311111111111112
sim_time: 98.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0010473709634317221
- -0.0006456539445339358
- 0.00805926868682849
wit_linear_acceleration_xyz:
- 0.0098285418212233
- 0.030899276704853103
- 9.812170167675687
wit_magnetic_field_xyz:
- 15.69510340691701
- 22.405832045493018
- -30.2260198086554
sim_true_position_xy:
- 63.95457336362866
- -19.19252835902213
sim_true_heading: -1.267467047403581
sim_true_latitude: 34.694826991028684
sim_true_longitude: 137.42069799745957
sim_true_wheel_angular_velo:
- 8.23794757409743
- 8.276319870316637
sim_gnss_error_en:
- -0.3903216401189804
- 1.121571617878353
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
