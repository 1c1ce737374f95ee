ublox_latitude: 34.6939664
ublox_longitude: 137.4206468
wit_EKF_rpy:
- -0.00018128565353406963
- 0.11636233597882278
- 104.01273645281906
whill_local_position_xyz:
- 54.38289050594282
- 86.31884220927826
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.10925426346218656
whill_steering: -0.05
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.311111111111112
- 8.118518518518519
sim_time: 115.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0024387072706871897
- -0.0007866361703008088
- -0.07312584021150977
wit_linear_acceleration_xyz:
- -0.008803201116652982
- -0.08957184019641544
- 9.805616776507305
wit_magnetic_field_xyz:
- 5.161384794665904
- -35.594849524258244
- -31.113669347472126
sim_true_position_xy:
- 59.48849208817989
- -114.98025904579022
sim_true_heading: 1.7996780361028453
sim_true_latitude: 34.693963533061094
sim_true_longitude: 137.4206492480979
sim_true_wheel_angular_velo:
- 8.322033020186725
- 8.091950739763822
sim_gnss_error_en:
- -0.2267650589138432
- 0.3140889806457823
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.05
- 0.99
sim_perturbation: ''
