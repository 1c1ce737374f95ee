ublox_latitude: 34.694502
ublox_longitude: 137.420575
wit_EKF_rpy:
- 0.2587416997601926
- -0.27511352857106763
- 16.687954644487633
whill_local_position_xyz:
- 7.974365468011128
- 56.66506791827813
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.617850778094815
whill_steering: 0.0
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.207407407407407
- 8.266666666666667
sim_time: 57.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0020607320863939224
- 0.00021204754871227043
- 0.017826853580484307
wit_linear_acceleration_xyz:
- 0.0027524758939954557
- 0.0647540195161819
- 9.829163980959935
wit_magnetic_field_xyz:
- 41.66255948750821
- -10.49333118816873
- -32.26964124545319
sim_true_position_xy:
- 51.6420080955201
- -55.26688414230536
sim_true_heading: 0.3003158027585151
sim_true_latitude: 34.69450180708896
sim_true_longitude: 137.4205636164479
sim_true_wheel_angular_velo:
- 8.253533716971292
- 8.303730812326005
sim_gnss_error_en:
- 1.0434146561199347
- 0.023677516233141793
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 1.0
sim_perturbation: ''
