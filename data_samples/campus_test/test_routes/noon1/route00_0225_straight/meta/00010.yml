ublox_latitude: 34.6945222
ublox_longitude: 137.4205712
wit_EKF_rpy:
- 0.24582874425129977
- 0.01587094089071953
- 16.536887945087035
whill_local_position_xyz:
- 7.883070715861185
- 58.52320972349449
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6138756281009312
whill_steering: -0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.303703703703704
- 8.244444444444445
sim_time: 58.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0019311828008794795
- -0.00167430917253515
- -0.011617194610237259
wit_linear_acceleration_xyz:
- -0.0138293109684582
- 0.026047811774979338
- 9.812899140790204
wit_magnetic_field_xyz:
- 40.47842435296211
- -11.649481886912076
- -31.41340853953587
sim_true_position_xy:
- 51.08554773371634
- -53.48511320616732
sim_true_heading: 0.29703028112870333
sim_true_latitude: 34.694517868513806
sim_true_longitude: 137.42055754339492
sim_true_wheel_angular_velo:
- 8.321460622852435
- 8.282513833566151
sim_gnss_error_en:
- 1.2557309416505604
- 0.483151502121027
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.99
sim_perturbation: ''
