ublox_latitude: 34.6957892
ublox_longitude: 137.4186099
wit_EKF_rpy:
- -0.17557138935403174
- 0.11378816091701847
- 113.07464350898168
whill_local_position_xyz:
- 1.3840841143188567
- -0.010657662854079649
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.013140228773927213
whill_steering: 0.0
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.777777777777778
- 6.822222222222223
sim_time: 2.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0004304173985259102
- 0.0029837017899329104
- -0.0021260154270211886
wit_linear_acceleration_xyz:
- 0.09159812727753991
- -0.030447462399481415
- 9.825318306354898
wit_magnetic_field_xyz:
- 0.3910343704468475
- -35.15878684224145
- -32.683595907563664
sim_true_position_xy:
- -127.11021599274122
- 87.25739445892053
sim_true_heading: 1.9654826922887292
sim_true_latitude: 34.69578655530054
sim_true_longitude: 137.4186127085644
sim_true_wheel_angular_velo:
- 6.785711037123244
- 6.7857615246415985
sim_gnss_error_en:
- -0.25910882459941026
- 0.29332352583671006
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
