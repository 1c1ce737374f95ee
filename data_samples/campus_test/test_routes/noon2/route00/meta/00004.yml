ublox_latitude: 34.6958014
ublox_longitude: 137.4186285
wit_EKF_rpy:
- 0.21338172522424553
- 0.3378369819827312
- 114.57523639483384
whill_local_position_xyz:
- 0.2752775754022736
- 0.00032631829832844607
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0010255501051592971
whill_steering: 0.0
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 4.066666666666666
- 4.037037037037037
sim_time: 1.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0006565319366690955
- -0.003413651137463367
- -0.003435129807151837
wit_linear_acceleration_xyz:
- 0.6312362564339484
- 0.03468019125987378
- 9.777471101806688
wit_magnetic_field_xyz:
- -1.380323239282769
- -36.466319241459665
- -33.04968324820025
sim_true_position_xy:
- -126.09831329055062
- 87.68270221454004
sim_true_heading: 1.9787542380644432
sim_true_latitude: 34.69579038927168
sim_true_longitude: 137.41862375249093
sim_true_wheel_angular_velo:
- 4.053333480967274
- 4.04926905768181
sim_gnss_error_en:
- 0.43517649157083776
- 1.226401905911421
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
