ublox_latitude: 34.6957915
ublox_longitude: 137.4185863
wit_EKF_rpy:
- 0.0311476316564617
- 0.33101274183324675
- 121.73407396207607
whill_local_position_xyz:
- 4.326156238297869
- 0.07386631138374185
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.12586456094042575
whill_steering: 0.34
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.911111111111111
- 7.533333333333333
sim_time: 5.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0013462198887033527
- -0.003527087658047049
- 0.18819683288823025
wit_linear_acceleration_xyz:
- -0.03443856741308107
- 0.2111274764836841
- 9.807439719221055
wit_magnetic_field_xyz:
- -5.043448578928545
- -34.724978786352814
- -33.19482299968597
sim_true_position_xy:
- -129.77511943856368
- 86.01889864425523
sim_true_heading: 2.102953560922865
sim_true_latitude: 34.69577539081
sim_true_longitude: 137.41858362377747
sim_true_wheel_angular_velo:
- 6.898529481042237
- 7.525402002511834
sim_gnss_error_en:
- 0.24887606460985084
- 1.7904893527809376
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
