ublox_latitude: 34.6946996
ublox_longitude: 137.420487
wit_EKF_rpy:
- -0.11668016709144034
- -0.0187190218552435
- 15.068959562946
whill_local_position_xyz:
- 6.2337320531929645
- 80.39737682799327
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6036906659893087
whill_steering: -0.01
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.207407407407407
- 8.207407407407407
sim_time: 76.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001869513429511989
- 0.0013104298271384872
- -0.008488140001049312
wit_linear_acceleration_xyz:
- -0.007894198167161942
- -0.029457784577252275
- 9.846409039197848
wit_magnetic_field_xyz:
- 41.29402569243485
- -9.717468414580265
- -32.2554804475015
sim_true_position_xy:
- 44.688018317083326
- -32.83078527472281
sim_true_heading: 0.27715714763888055
sim_true_latitude: 34.69470405287691
sim_true_longitude: 137.4204877223862
sim_true_wheel_angular_velo:
- 8.213994183598789
- 8.187704106258241
sim_gnss_error_en:
- -0.06288570958628681
- -0.4970156488255556
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.98
sim_perturbation: ''
