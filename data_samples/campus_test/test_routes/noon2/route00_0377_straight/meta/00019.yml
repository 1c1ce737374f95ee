ublox_latitude: 34.6948369
ublox_longitude: 137.420722
wit_EKF_rpy:
- 0.20690455740628247
- 0.38166754172721573
- -73.86831251660668
whill_local_position_xyz:
- 27.942517451731376
- 89.78092947611415
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.10219472806311065
whill_steering: 0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.200000000000001
- 8.237037037037037
sim_time: 99.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00027993337314909366
- -0.003406746224929206
- 0.013467043649712162
wit_linear_acceleration_xyz:
- -0.04309284556984186
- 0.05342060362531434
- 9.80486303058144
wit_magnetic_field_xyz:
- 14.976801050605372
- 22.078067551675932
- -31.053417360703538
sim_true_position_xy:
- 64.98835029239427
- -18.853364792699264
sim_true_heading: -1.2647891775015754
sim_true_latitude: 34.69483004828155
sim_true_longitude: 137.42070928008246
sim_true_wheel_angular_velo:
- 8.184693923613183
- 8.235450913688357
sim_gnss_error_en:
- 1.1653358188518954
- 0.7620393916289718
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.99
sim_perturbation: ''
