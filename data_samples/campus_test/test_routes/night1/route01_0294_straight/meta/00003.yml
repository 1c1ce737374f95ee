ublox_latitude: 34.6942984
ublox_longitude: 137.4206627
wit_EKF_rpy:
- -0.04966906495590502
- 0.028383345898862235
- -163.6869593019379
whill_local_position_xyz:
- 39.47534177701494
- 50.49681993492304
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5667453750705365
whill_steering: -0.02
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.266666666666667
- 8.200000000000001
sim_time: 74.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002931799899402721
- -0.0003187286155139586
- -0.005385436997902445
wit_linear_acceleration_xyz:
- -0.015977479781756322
- -0.013775130978303782
- 9.823445755878524
wit_magnetic_field_xyz:
- -22.493865316039315
- -3.024542869101773
- -29.998438519009774
sim_true_position_xy:
- 61.19971375834418
- -76.39733299387554
sim_true_heading: -2.8395003386883158
sim_true_latitude: 34.69431133060066
sim_true_longitude: 137.4206679268977
sim_true_wheel_angular_velo:
- 8.257474832218646
- 8.246022245724225
sim_gnss_error_en:
- -0.47905362554438147
- -1.435041875203133
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.98
sim_perturbation: ''
