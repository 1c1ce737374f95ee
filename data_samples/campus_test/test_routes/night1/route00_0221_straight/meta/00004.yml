ublox_latitude: 34.6944823
ublox_longitude: 137.4205595
wit_EKF_rpy:
- -0.07451365999081175
- -0.024740692345576902
- 16.664243423121494
whill_local_position_xyz:
- 7.649126157713032
- 55.9433242870877
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6371444456047655
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.14074074074074
- 8.274074074074074
sim_time: 56.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0021380556620085337
- 0.002820297440871041
- 0.02605571562161693
wit_linear_acceleration_xyz:
- -0.006855905994335918
- 0.020062329736117126
- 9.85441593220503
wit_magnetic_field_xyz:
- 40.905880816337785
- -10.205629022312918
- -32.86522892427261
sim_true_position_xy:
- 51.92722722139118
- -56.195908079512854
sim_true_heading: 0.3072445578956122
sim_true_latitude: 34.69449343258489
sim_true_longitude: 137.42056672924787
sim_true_wheel_angular_velo:
- 8.156016275575736
- 8.235926676865956
sim_gnss_error_en:
- -0.6607068672721843
- -1.2345522971623168
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
