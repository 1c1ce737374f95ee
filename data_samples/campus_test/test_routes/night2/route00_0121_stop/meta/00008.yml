ublox_latitude: 34.6942098
ublox_longitude: 137.4206615
wit_EKF_rpy:
- 0.059384094043255266
- 0.3384650529675114
- 15.987761813225848
whill_local_position_xyz:
- 9.354488107087766
- 24.391051686818418
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6353136251811713
whill_steering: 0.0
whill_throttle: 0.93
whill_LR_wheel_angular_velo:
- 4.377777777777778
- 4.340740740740741
sim_time: 32.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0006421626706655274
- -0.003100829099491311
- 0.009145285490440185
wit_linear_acceleration_xyz:
- 0.5532200064310691
- 0.014934471275927074
- 9.799757983413448
wit_magnetic_field_xyz:
- 41.15662778003072
- -9.661534444052313
- -32.67040343569601
sim_true_position_xy:
- 61.12619901857435
- -86.34470128594683
sim_true_heading: 0.29795851378918004
sim_true_latitude: 34.694221662155776
sim_true_longitude: 137.42066712384644
sim_true_wheel_angular_velo:
- 4.336785629994293
- 4.359554933185406
sim_gnss_error_en:
- -0.5131094293620321
- -1.3159885958676707
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.93
sim_perturbation: ''
