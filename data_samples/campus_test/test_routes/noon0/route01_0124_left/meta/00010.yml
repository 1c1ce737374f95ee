ublox_latitude: 34.694748
ublox_longitude: 137.4205282
wit_EKF_rpy:
- 0.04880552924379727
- -0.16036560807614142
- 122.67702249296082
whill_local_position_xyz:
- 36.538362076856544
- 0.00545346025656172
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.2242684648510226
whill_steering: 0.36
whill_throttle: 0.79
whill_LR_wheel_angular_velo:
- 6.185185185185185
- 7.022222222222222
sim_time: 33.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0035210860141168154
- -0.002330337593898134
- 0.26736821396109084
wit_linear_acceleration_xyz:
- -0.005979276042024006
- 0.27202686236687773
- 9.773089086509833
wit_magnetic_field_xyz:
- -5.477502545099792
- -33.32824353336609
- -32.81800521914767
sim_true_position_xy:
- 48.515188346219745
- -27.48515420417248
sim_true_heading: 2.1148525684310036
sim_true_latitude: 34.69475223976051
sim_true_longitude: 137.42052949220022
sim_true_wheel_angular_velo:
- 6.200072358814039
- 7.062392572640858
sim_gnss_error_en:
- -0.11384820940835276
- -0.4711932880292968
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.36
- 0.79
sim_perturbation: ''
