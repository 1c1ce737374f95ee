ublox_latitude: 34.6947402
ublox_longitude: 137.4205264
wit_EKF_rpy:
- 0.14010956376623956
- 0.16452272980957153
- 145.11735640815505
whill_local_position_xyz:
- 37.8365562146532
- 0.7132105768715535
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.6507579535949517
whill_steering: 0.41
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.059259259259259
- 7.266666666666667
sim_time: 32.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0020628197879783206
- -0.002435382415502938
- 0.3844218334125587
wit_linear_acceleration_xyz:
- 0.01627907180887036
- 0.4104791287320549
- 9.808661222651965
wit_magnetic_field_xyz:
- -14.745843299731435
- -27.624568484073542
- -31.26961691139624
sim_true_position_xy:
- 47.577486937562746
- -28.305357216309485
sim_true_heading: 2.531357623402557
sim_true_latitude: 34.69474484625842
sim_true_longitude: 137.42051925813047
sim_true_wheel_angular_velo:
- 6.043821971464399
- 7.28478189210971
sim_gnss_error_en:
- 0.6531494300857078
- -0.5195345485530756
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.41
- 0.81
sim_perturbation: ''
