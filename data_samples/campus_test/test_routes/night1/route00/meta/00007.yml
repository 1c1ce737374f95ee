ublox_latitude: 34.6957915
ublox_longitude: 137.4186145
wit_EKF_rpy:
- -0.06253365428910768
- 0.0860441163746484
- 113.21405545369291
whill_local_position_xyz:
- 0.8887326316990936
- -0.00457983501656493
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.01072706083099565
whill_steering: 0.0
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.296296296296297
- 6.318518518518519
sim_time: 1.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002002787095847794
- 0.0010355470633807043
- -0.007965546187043296
wit_linear_acceleration_xyz:
- 0.2518925232690269
- -0.016543917593729786
- 9.837917544451503
wit_magnetic_field_xyz:
- 0.00011123647000002568
- -35.3642998991232
- -32.429572416742474
sim_true_position_xy:
- -126.65535615150603
- 87.44726427480046
sim_true_heading: 1.9676748512849747
sim_true_latitude: 34.69578826689785
sim_true_longitude: 137.4186176729139
sim_true_wheel_angular_velo:
- 6.30264221309943
- 6.277667852637805
sim_gnss_error_en:
- -0.29156936615547835
- 0.3546937557162499
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
