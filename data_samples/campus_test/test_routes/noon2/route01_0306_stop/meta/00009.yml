ublox_latitude: 34.6942599
ublox_longitude: 137.4206991
wit_EKF_rpy:
- 0.09578995393905994
- -0.22513097842462404
- -162.26608909956354
whill_local_position_xyz:
- 39.53009016938497
- 55.188403773267225
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.550773449807271
whill_steering: 0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 7.140740740740741
- 7.155555555555556
sim_time: 78.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00024245858222927944
- -0.0029496615104321906
- 0.023433701254489098
wit_linear_acceleration_xyz:
- 0.30504310848267163
- 0.04231660234051756
- 9.766731239272156
wit_magnetic_field_xyz:
- -22.455639226879004
- -2.9964791447421186
- -31.179722722940703
sim_true_position_xy:
- 62.5383391062827
- -80.72588142721703
sim_true_heading: -2.855612370139376
sim_true_latitude: 34.69427231173478
sim_true_longitude: 137.42068253618618
sim_true_wheel_angular_velo:
- 7.114669136715016
- 7.189147384626197
sim_gnss_error_en:
- 1.5177249890473279
- -1.3756690399442828
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.99
sim_perturbation: ''
