ublox_latitude: 34.6947319
ublox_longitude: 137.4204787
wit_EKF_rpy:
- -0.11637003109018126
- -0.01044150490341281
- -11.174249833149352
whill_local_position_xyz:
- 6.66137108325561
- 84.35835765408487
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.144621840870118
whill_steering: -0.26
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.6
- 7.785185185185186
sim_time: 79.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002489350328170733
- 0.00034103573484057267
- -0.2737683385955323
wit_linear_acceleration_xyz:
- 0.02401470812453623
- -0.35534895773801484
- 9.835906320328979
wit_magnetic_field_xyz:
- 40.71762935556078
- 4.058236834001735
- -32.34621134447991
sim_true_position_xy:
- 44.14453251104594
- -28.88944317253858
sim_true_heading: -0.18099384043657718
sim_true_latitude: 34.6947395812933
sim_true_longitude: 137.42048179102017
sim_true_wheel_angular_velo:
- 8.617614100802399
- 7.741462626530955
sim_gnss_error_en:
- -0.2812134936748838
- -0.8550173735873747
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.26
- 0.99
sim_perturbation: ''
