ublox_latitude: 34.6939679
ublox_longitude: 137.4206293
wit_EKF_rpy:
- -0.020651213664872308
- -0.16803676914105778
- 103.59466462986208
whill_local_position_xyz:
- 53.78364378962759
- 87.36691963073997
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.06959175427411979
whill_steering: 0.05
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.303703703703704
- 8.333333333333334
sim_time: 114.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0016278195216767272
- 0.0017839687026491786
- 0.033332627558407255
wit_linear_acceleration_xyz:
- 0.0286339865488259
- 0.037910191332131776
- 9.763349878268075
wit_magnetic_field_xyz:
- 6.394076594487978
- -35.55520409754396
- -32.10234229177472
sim_true_position_xy:
- 57.690171292143006
- -115.27679501185484
sim_true_heading: 1.7929446753333043
sim_true_latitude: 34.69396086010314
sim_true_longitude: 137.42062962148577
sim_true_wheel_angular_velo:
- 8.226808463222168
- 8.339304106903619
sim_gnss_error_en:
- -0.030130759695014248
- 0.7787825817515124
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.05
- 1.0
sim_perturbation: ''
