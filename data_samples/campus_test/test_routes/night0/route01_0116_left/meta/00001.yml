ublox_latitude: 34.6947671
ublox_longitude: 137.4205558
wit_EKF_rpy:
- 0.19649415778956214
- 0.20740189054411287
- 108.78967214548338
whill_local_position_xyz:
- 34.61935261878982
- -0.06190356160852569
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.01250243372247713
whill_steering: 0.04
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.651851851851852
- 6.837037037037037
sim_time: 29.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0010042074779887061
- -0.000984682519701358
- 0.02854833451356683
wit_linear_acceleration_xyz:
- -0.04662218587245821
- 0.06114411596495417
- 9.81000632530355
wit_magnetic_field_xyz:
- 2.2331391996174963
- -36.54769320510285
- -32.08554928597192
sim_true_position_xy:
- 50.60956932318137
- -26.61807877944979
sim_true_heading: 1.8717900544216164
sim_true_latitude: 34.69476005572661
sim_true_longitude: 137.42055235021542
sim_true_wheel_angular_velo:
- 6.665763658925748
- 6.757750614136073
sim_gnss_error_en:
- 0.3151049003667443
- 0.7848905565447969
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.81
sim_perturbation: ''
