ublox_latitude: 34.6943146
ublox_longitude: 137.4206561
wit_EKF_rpy:
- -0.2619835958246492
- -0.038739925555576475
- -163.12905770772417
whill_local_position_xyz:
- 39.384791951179764
- 49.3702072195816
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5686043741797113
whill_steering: 0.01
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.11111111111111
- 8.281481481481482
sim_time: 75.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0030914824582886457
- 0.000986536464030695
- 0.02114242233205551
wit_linear_acceleration_xyz:
- 0.006646385711852406
- -0.022150912835569116
- 9.82980235305276
wit_magnetic_field_xyz:
- -22.19839821490981
- -2.8867375971950464
- -30.892899145532805
sim_true_position_xy:
- 60.75223008940151
- -75.01194575973393
sim_true_heading: -2.8425398472750207
sim_true_latitude: 34.69432381890766
sim_true_longitude: 137.42066304321008
sim_true_wheel_angular_velo:
- 8.153142875226154
- 8.211234334527356
sim_gnss_error_en:
- -0.6320495787255391
- -1.019711095594252
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.98
sim_perturbation: ''
