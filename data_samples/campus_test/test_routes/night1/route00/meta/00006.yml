ublox_latitude: 34.6957932
ublox_longitude: 137.4186118
wit_EKF_rpy:
- 0.04644040109269196
- -0.17731028016322994
- 113.24328707398278
whill_local_position_xyz:
- 0.6593544531005854
- -0.0023686545830422707
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.008406607106751793
whill_steering: 0.0
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 5.8
- 5.8
sim_time: 1.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0011944986872185097
- 0.0009867628959848783
- -0.011888057833532209
wit_linear_acceleration_xyz:
- 0.36378002656652736
- -0.0012051564683097041
- 9.838464407815298
wit_magnetic_field_xyz:
- 0.3060362957375671
- -35.02752477512904
- -33.003482937253644
sim_true_position_xy:
- -126.44589301391333
- 87.53532763702079
sim_true_heading: 1.9700953200814366
sim_true_latitude: 34.69578906075213
sim_true_longitude: 137.41861995899887
sim_true_wheel_angular_velo:
- 5.812956008017099
- 5.775072480641014
sim_gnss_error_en:
- -0.745361456530688
- 0.46457678354437265
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
