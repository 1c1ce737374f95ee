ublox_latitude: 34.6957773
ublox_longitude: 137.4186121
wit_EKF_rpy:
- 0.11166835554442542
- -0.249326310951025
- 114.73051207463955
whill_local_position_xyz:
- 2.1669387616298175
- 0.013793315976751564
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.013562799980495597
whill_steering: 0.0
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.0888888888888895
- 7.125925925925926
sim_time: 3.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.003366682804994108
- -0.0007603464831266339
- 0.00868050218554649
wit_linear_acceleration_xyz:
- 0.04273452029050049
- 0.027492336618525463
- 9.820413807905984
wit_magnetic_field_xyz:
- -0.7587623560059991
- -36.25809614871331
- -31.972726074737494
sim_true_position_xy:
- -127.82216995596697
- 86.92497649990881
sim_true_heading: 1.9911901860827772
sim_true_latitude: 34.69578355870116
sim_true_longitude: 137.41860493829006
sim_true_wheel_angular_velo:
- 7.1101142672564865
- 7.133058121206571
sim_gnss_error_en:
- 0.6549405155320969
- -0.6911128659897137
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
