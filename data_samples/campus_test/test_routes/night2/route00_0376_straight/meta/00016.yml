ublox_latitude: 34.6948167
ublox_longitude: 137.4206743
wit_EKF_rpy:
- 0.04533020060055196
- -0.09636350547257838
- -72.86494987593986
whill_local_position_xyz:
- 25.372631440115203
- 88.97352944456895
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.06859726638140443
whill_steering: 0.04
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.296296296296296
- 8.281481481481482
sim_time: 98.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0002932893788950081
- -0.00415936309303753
- 0.03294559534674507
wit_linear_acceleration_xyz:
- -0.016819905937133235
- 0.04772247575037818
- 9.818535577691101
wit_magnetic_field_xyz:
- 15.156612336856078
- 23.69256187245939
- -31.269460034308608
sim_true_position_xy:
- 61.87953314944345
- -19.867939803833753
sim_true_heading: -1.272488526627461
sim_true_latitude: 34.6948209028031
sim_true_longitude: 137.42067535051052
sim_true_wheel_angular_velo:
- 8.250618734245066
- 8.355772252991597
sim_gnss_error_en:
- -0.09514378304639204
- -0.4644714434941885
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.99
sim_perturbation: ''
