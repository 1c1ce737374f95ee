ublox_latitude: 34.6942626
ublox_longitude: 137.4206814
wit_EKF_rpy:
- -0.14836497388029388
- 0.004654965223051165
- -163.88672167419094
whill_local_position_xyz:
- 39.516143853161815
- 55.402629442519775
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5634240615328696
whill_steering: -0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.051851851851852
- 8.0
sim_time: 78.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.001709446020299951
- -0.0018297559513222202
- -0.008457290572174127
wit_linear_acceleration_xyz:
- 0.02142497791572832
- -0.03418380812596674
- 9.812872614322949
wit_magnetic_field_xyz:
- -22.71547914541398
- -3.0055077178682965
- -30.090550411547937
sim_true_position_xy:
- 62.640518235944256
- -81.09409432198515
sim_true_heading: -2.8431276805414067
sim_true_latitude: 34.694268992551216
sim_true_longitude: 137.42068365133002
sim_true_wheel_angular_velo:
- 8.04937911037946
- 8.030605680434869
sim_gnss_error_en:
- -0.20797235725716262
- -0.7113721726277078
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.99
sim_perturbation: ''
