ublox_latitude: 34.6957766
ublox_longitude: 137.4186069
wit_EKF_rpy:
- 0.22768370329473545
- 0.011905246642027127
- 115.34475760888992
whill_local_position_xyz:
- 2.9706445731002997
- 0.025523299631629394
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.021601017538099974
whill_steering: 0.1
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 7.066666666666667
- 7.162962962962963
sim_time: 3.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0007630781646809598
- -0.001337723745260058
- 0.0256528938055966
wit_linear_acceleration_xyz:
- -0.0020416975754037787
- 0.06481571441230743
- 9.825897128210382
wit_magnetic_field_xyz:
- -1.6151573160065054
- -35.25877706860643
- -31.894827652974723
sim_true_position_xy:
- -128.56064152540534
- 86.59117928289285
sim_true_heading: 2.000703640891592
sim_true_latitude: 34.69578054966491
sim_true_longitude: 137.4185968786012
sim_true_wheel_angular_velo:
- 7.10504616714266
- 7.183918262112392
sim_gnss_error_en:
- 0.9138580444396491
- -0.43514353938333106
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
