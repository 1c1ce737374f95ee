ublox_latitude: 34.6948126
ublox_longitude: 137.4206576
wit_EKF_rpy:
- -0.0007791700995402729
- 0.27568927061500714
- -73.70314012100975
whill_local_position_xyz:
- 24.133070832030015
- 88.90145725700401
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.05453204234617681
whill_steering: 0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.362962962962964
- 8.214814814814815
sim_time: 97.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.001257964419805982
- -0.004194459127085447
- -0.009346490396976955
wit_linear_acceleration_xyz:
- -0.04722912853654864
- -0.01276393152925042
- 9.815430412966405
wit_magnetic_field_xyz:
- 14.99994043043344
- 22.54397487042398
- -31.645544817792565
sim_true_position_xy:
- 60.68877225699172
- -20.2204611979538
sim_true_heading: -1.2863686523918758
sim_true_latitude: 34.694817725145114
sim_true_longitude: 137.4206623545731
sim_true_wheel_angular_velo:
- 8.299259736982297
- 8.265107259805701
sim_gnss_error_en:
- -0.4353350285549338
- -0.5686886892555244
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.99
sim_perturbation: ''
