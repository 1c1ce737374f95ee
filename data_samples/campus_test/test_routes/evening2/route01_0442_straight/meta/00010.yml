ublox_latitude: 34.6939721
ublox_longitude: 137.420643
wit_EKF_rpy:
- 0.06711702425093809
- -0.01076013474826359
- 102.49942110674385
whill_local_position_xyz:
- 52.5422204300653
- 87.47066938673237
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.09070402005757064
whill_steering: 0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.355555555555556
- 8.281481481481482
sim_time: 113.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0007154490381095537
- 0.0009754978716960418
- -0.0012792097726369047
wit_linear_acceleration_xyz:
- 0.0018338331019360533
- 0.009743137618191131
- 9.764824159330633
wit_magnetic_field_xyz:
- 6.286675670011224
- -35.29850734281845
- -32.607817517186874
sim_true_position_xy:
- 58.903217098138434
- -115.02041261300005
sim_true_heading: 1.7716683410118481
sim_true_latitude: 34.69396317113909
sim_true_longitude: 137.4206428604955
sim_true_wheel_angular_velo:
- 8.275019201255699
- 8.274321961318257
sim_gnss_error_en:
- 0.01553825224081859
- 0.9872578333276865
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.99
sim_perturbation: ''
