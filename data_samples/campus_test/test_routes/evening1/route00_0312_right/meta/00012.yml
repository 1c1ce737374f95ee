ublox_latitude: 34.6947211
ublox_longitude: 137.4204865
wit_EKF_rpy:
- -0.02263415687885619
- 0.14453619580180813
- -0.27622582166245296
whill_local_position_xyz:
- 5.866858730266565
- 83.33506625199855
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.3044752941359
whill_steering: -0.28
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.614814814814816
- 7.725925925925926
sim_time: 81.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0027672511106464604
- 0.0024038835279752415
- -0.26781633101899016
wit_linear_acceleration_xyz:
- -0.024782055934141112
- -0.3347524889331141
- 9.823865102230641
wit_magnetic_field_xyz:
- 41.51811201835638
- -1.4775924852805193
- -32.055885025945535
sim_true_position_xy:
- 44.06589724929655
- -29.56680192244774
sim_true_heading: -0.03500509331089452
sim_true_latitude: 34.694733475389846
sim_true_longitude: 137.4204809327639
sim_true_wheel_angular_velo:
- 8.626862973181002
- 7.758771514239165
sim_gnss_error_en:
- 0.5106486404293682
- -1.368566720681427
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.28
- 0.98
sim_perturbation: ''
