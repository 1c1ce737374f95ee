ublox_latitude: 34.6939656
ublox_longitude: 137.4206205
wit_EKF_rpy:
- -0.010898108212121914
- -0.0631884641958311
- 101.40977285986878
whill_local_position_xyz:
- 56.8239140269302
- 85.94772968038187
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.15272677260684853
whill_steering: 0.07
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.170370370370371
- 8.37037037037037
sim_time: 117.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0033371327856390447
- -0.0011478885422736176
- 0.039329978291001884
wit_linear_acceleration_xyz:
- 0.010793153517086446
- 0.04739878203368359
- 9.786626247915146
wit_magnetic_field_xyz:
- 7.288842859129901
- -35.53830246836628
- -31.476252670934983
sim_true_position_xy:
- 57.06307993147525
- -115.44063077126152
sim_true_heading: 1.7570446997421278
sim_true_latitude: 34.69395938327539
sim_true_longitude: 137.42062277749795
sim_true_wheel_angular_velo:
- 8.208012129943507
- 8.338640976777771
sim_gnss_error_en:
- -0.20680361645513876
- 0.6945766500950793
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.07
- 1.0
sim_perturbation: ''
