ublox_latitude: 34.6957863
ublox_longitude: 137.4185958
wit_EKF_rpy:
- -0.2916270242974931
- 0.4026669494464796
- 113.8548858151133
whill_local_position_xyz:
- 2.9197587102335563
- -0.008083434192638045
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.003522545872552056
whill_steering: 0.1
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 6.962962962962963
- 7.162962962962963
sim_time: 3.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0004853486236009435
- 0.002625430024245227
- 0.029997729957800826
wit_linear_acceleration_xyz:
- -0.024790291071332758
- -0.018889948263851503
- 9.851172176422748
wit_magnetic_field_xyz:
- -1.0901615070322825
- -35.45091668889186
- -31.581788858839445
sim_true_position_xy:
- -128.51390365141592
- 86.64884745936305
sim_true_heading: 1.9818662552578292
sim_true_latitude: 34.695781069508236
sim_true_longitude: 137.41859738869346
sim_true_wheel_angular_velo:
- 6.994261043958265
- 7.093599195641422
sim_gnss_error_en:
- -0.14181024835652986
- 0.5750914810750993
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
