ublox_latitude: 34.6946315
ublox_longitude: 137.4205568
wit_EKF_rpy:
- 0.21391497654506153
- -0.08697546320020165
- -161.45320967097945
whill_local_position_xyz:
- 39.013448164359055
- 12.524062290504947
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.57935849951831
whill_steering: -0.05
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.311111111111112
- 8.133333333333333
sim_time: 43.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0025650027793958767
- -0.0027086202825565954
- -0.040185300204318784
wit_linear_acceleration_xyz:
- -0.007293771571374322
- -0.009817206655784793
- 9.83415974065317
wit_magnetic_field_xyz:
- -22.549982758279015
- -2.028504034437589
- -30.605900116832302
sim_true_position_xy:
- 50.05537998923691
- -39.90715014569978
sim_true_heading: -2.823552750746543
sim_true_latitude: 34.69464026423699
sim_true_longitude: 137.42054630103462
sim_true_wheel_angular_velo:
- 8.279017593801754
- 8.155844538284423
sim_gnss_error_en:
- 0.9601475851640398
- -0.9723375927921127
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.05
- 0.99
sim_perturbation: ''
