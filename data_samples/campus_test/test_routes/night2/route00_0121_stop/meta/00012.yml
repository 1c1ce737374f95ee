ublox_latitude: 34.6942172
ublox_longitude: 137.4206544
wit_EKF_rpy:
- 0.16675612164899678
- 0.42222631349761236
- 16.22557496511778
whill_local_position_xyz:
- 9.291640262386107
- 25.333263198159802
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6385381174344893
whill_steering: 0.0
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 7.466666666666667
- 7.340740740740741
sim_time: 33.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00032803126234587344
- -0.003233834406214894
- 0.003538751580010709
wit_linear_acceleration_xyz:
- 0.17240135068738807
- 0.030404119751572044
- 9.775972933430426
wit_magnetic_field_xyz:
- 41.39949550203833
- -10.524707442589799
- -32.02401201538147
sim_true_position_xy:
- 60.850439368913335
- -85.45415223603864
sim_true_heading: 0.3014214020375614
sim_true_latitude: 34.69422968983848
sim_true_longitude: 137.42066411430358
sim_true_wheel_angular_velo:
- 7.390275628589023
- 7.3945761944554365
sim_gnss_error_en:
- -0.8905085288915069
- -1.3865156262741418
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.97
sim_perturbation: ''
