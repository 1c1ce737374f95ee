ublox_latitude: 34.6957655
ublox_longitude: 137.4185875
wit_EKF_rpy:
- -0.07730618521178442
- 0.10148255779776362
- 125.26505271242326
whill_local_position_xyz:
- 4.544640009241802
- 0.14949912401520563
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.20434830304089252
whill_steering: 0.36
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.792592592592593
- 7.533333333333333
sim_time: 5.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0033184430273165864
- 0.0024267471970948716
- 0.232663966112875
wit_linear_acceleration_xyz:
- -0.02850040798098258
- 0.2340051669173214
- 9.817759742963556
wit_magnetic_field_xyz:
- -6.500235629501055
- -34.81855380472316
- -32.68813745105003
sim_true_position_xy:
- -129.96041043950524
- 85.85235784513053
sim_true_heading: 2.182817044999328
sim_true_latitude: 34.69577388954
sim_true_longitude: 137.41858160152196
sim_true_wheel_angular_velo:
- 6.820991719573837
- 7.5685923259689725
sim_gnss_error_en:
- 0.5407131827773304
- -0.9288118161449986
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
