ublox_latitude: 34.6947566
ublox_longitude: 137.4205594
wit_EKF_rpy:
- 0.11916344851306944
- -0.24362943436959897
- 107.08874840144894
whill_local_position_xyz:
- 34.466240635736895
- 0.09629862884360103
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.012972541936612984
whill_steering: 0.02
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.792592592592593
- 6.733333333333333
sim_time: 29.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.003029144544869004
- -0.003782445080612741
- -0.0038167387889554366
wit_linear_acceleration_xyz:
- -0.013728221789610202
- 0.018887438970329525
- 9.836701679869034
wit_magnetic_field_xyz:
- 3.3262201751609934
- -35.8962987430393
- -32.49513201441183
sim_true_position_xy:
- 50.60025537726497
- -26.69078948367212
sim_true_heading: 1.86741877774271
sim_true_latitude: 34.694759400291844
sim_true_longitude: 137.42055224855915
sim_true_wheel_angular_velo:
- 6.774852795895276
- 6.770153226726463
sim_gnss_error_en:
- 0.6552561499213614
- -0.3052450324394978
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.81
sim_perturbation: ''
