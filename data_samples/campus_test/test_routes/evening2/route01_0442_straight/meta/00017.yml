ublox_latitude: 34.6939675
ublox_longitude: 137.4206198
wit_EKF_rpy:
- 0.09631271152857204
- 0.500241332921093
- 105.10605135477033
whill_local_position_xyz:
- 54.72024507904698
- 87.31530518628325
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.04094413031103503
whill_steering: 0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.340740740740742
- 8.333333333333334
sim_time: 114.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0023099482146739887
- 0.0020732599643484024
- 0.033475809630148116
wit_linear_acceleration_xyz:
- -0.06337931497163568
- 0.05811501349707749
- 9.804218335844974
wit_magnetic_field_xyz:
- 5.219569638114809
- -35.408140133986045
- -32.372384721803485
sim_true_position_xy:
- 56.782512593170416
- -115.49564001991878
sim_true_heading: 1.8215710490770674
sim_true_latitude: 34.693958887421736
sim_true_longitude: 137.42061971542637
sim_true_wheel_angular_velo:
- 8.237287945157902
- 8.343776262205937
sim_gnss_error_en:
- 0.009451294897143782
- 0.9549730856326923
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.99
sim_perturbation: ''
