ublox_latitude: 34.6957997
ublox_longitude: 137.4186071
wit_EKF_rpy:
- 0.052214564036635894
- 0.06521883940728405
- 114.98416190704148
whill_local_position_xyz:
- 2.1716057018804884
- 0.003901784959024113
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.004441003595879749
whill_steering: 0.0
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 7.103703703703704
- 7.103703703703704
sim_time: 3.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001428469207328611
- -0.0018044138910530223
- -0.000385699689161924
wit_linear_acceleration_xyz:
- 0.03328435874738306
- 0.011076712559662435
- 9.804303075166299
wit_magnetic_field_xyz:
- -1.1598574552126975
- -35.923396374134704
- -32.593021542761505
sim_true_position_xy:
- -127.82606470974287
- 86.93418932467331
sim_true_heading: 1.9820474031601565
sim_true_latitude: 34.69578364174772
sim_true_longitude: 137.41860489578107
sim_true_wheel_angular_velo:
- 7.08573648595103
- 7.090775182155098
sim_gnss_error_en:
- 0.2055927675903791
- 1.7789585499470635
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
