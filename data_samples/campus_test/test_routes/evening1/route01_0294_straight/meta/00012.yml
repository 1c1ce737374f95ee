ublox_latitude: 34.6942808
ublox_longitude: 137.4206771
wit_EKF_rpy:
- 0.08074973066326044
- 0.08596979306449934
- -163.19359192083115
whill_local_position_xyz:
- 39.833173650740505
- 53.572496564955955
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5554234886207718
whill_steering: 0.03
whill_throttle: 0.57
whill_LR_wheel_angular_velo:
- 7.103703703703704
- 7.037037037037037
sim_time: 76.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0005978463172624833
- 0.0037651970635548333
- 0.029153415059683076
wit_linear_acceleration_xyz:
- -0.43693030222166934
- 0.04462592232638214
- 9.802389994553709
wit_magnetic_field_xyz:
- -23.352799963890682
- -2.5777720970053988
- -31.635668690348275
sim_true_position_xy:
- 61.95850578020405
- -78.95236326994481
sim_true_heading: -2.8444928969407197
sim_true_latitude: 34.69428829877465
sim_true_longitude: 137.42067620808245
sim_true_wheel_angular_velo:
- 6.976254739931527
- 7.071429130783217
sim_gnss_error_en:
- 0.07813170137345599
- -0.8277470115996717
sim_target_speed: 0.7011464206119948
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.57
sim_perturbation: ''
