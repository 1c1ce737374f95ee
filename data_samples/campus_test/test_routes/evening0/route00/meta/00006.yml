ublox_latitude: 34.6957747
ublox_longitude: 137.4186237
wit_EKF_rpy:
- -0.08179885323571703
- -0.10816210448013225
- 113.33479191181105
whill_local_position_xyz:
- 0.6597716139142624
- 0.006044519779190498
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.015491234121463634
whill_steering: -0.01
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 5.8
- 5.844444444444445
sim_time: 1.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0018410487335907345
- -0.0005018071060230039
- 0.015444383247265568
wit_linear_acceleration_xyz:
- 0.3963211254315118
- -0.0018543375288002512
- 9.822786075159096
wit_magnetic_field_xyz:
- -1.1000872560834296
- -36.59021147625182
- -32.16322280874327
sim_true_position_xy:
- -126.44329447583496
- 87.52793139697097
sim_true_heading: 1.9931241662677808
sim_true_latitude: 34.69578899408063
sim_true_longitude: 137.41861998736067
sim_true_wheel_angular_velo:
- 5.802762878663994
- 5.842058838294044
sim_gnss_error_en:
- 0.339900600462794
- -1.5839050197937654
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
