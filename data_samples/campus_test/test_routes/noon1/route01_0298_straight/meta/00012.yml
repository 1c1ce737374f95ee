ublox_latitude: 34.6942889
ublox_longitude: 137.4206675
wit_EKF_rpy:
- -0.1860494703024615
- -0.06338652665804954
- -163.87896468003467
whill_local_position_xyz:
- 39.38564863831226
- 52.46400091304551
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.55557780239494
whill_steering: -0.01
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.185185185185185
- 8.266666666666667
sim_time: 77.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002515792807192899
- 0.0020053553934218102
- -0.011726875028376639
wit_linear_acceleration_xyz:
- 0.010857997723525168
- -0.04952381043273471
- 9.814607972228936
wit_magnetic_field_xyz:
- -22.51018860608012
- -3.1578943629719705
- -30.91982085842343
sim_true_position_xy:
- 61.66678217978047
- -77.95828359261417
sim_true_heading: -2.855710014429396
sim_true_latitude: 34.69429725971341
sim_true_longitude: 137.42067302431678
sim_true_wheel_angular_velo:
- 8.231550709409769
- 8.186549726867646
sim_gnss_error_en:
- -0.5093138036662362
- -0.9230833167403129
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.98
sim_perturbation: ''
