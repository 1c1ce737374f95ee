ublox_latitude: 34.6940993
ublox_longitude: 137.4207209
wit_EKF_rpy:
- 0.13915910868381792
- 0.4258415935836967
- 18.683185741297994
whill_local_position_xyz:
- 10.247967505016181
- 10.257895282254383
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.652169544070631
whill_steering: 0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.118518518518519
- 8.207407407407407
sim_time: 19.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0019035484729836125
- -0.0013508922552452323
- 0.031621176516258474
wit_linear_acceleration_xyz:
- -0.017383646658643795
- 0.06225868039124102
- 9.813553287764433
wit_magnetic_field_xyz:
- 41.086409928873614
- -11.363677107310439
- -31.56483632505518
sim_true_position_xy:
- 65.2987227252738
- -99.88513207348214
sim_true_heading: 0.31229234242042914
sim_true_latitude: 34.69409960454405
sim_true_longitude: 137.42071266121275
sim_true_wheel_angular_velo:
- 8.118643296267756
- 8.211632180092272
sim_gnss_error_en:
- 0.7542929054207391
- -0.038709940026312284
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.99
sim_perturbation: ''
