ublox_latitude: 34.6939677
ublox_longitude: 137.4206866
wit_EKF_rpy:
- 0.03431467490948575
- -0.13999986189511449
- 107.41975603218023
whill_local_position_xyz:
- 50.17151336241557
- 87.07747627625261
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.008841861674728958
whill_steering: -0.05
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.340740740740742
- 8.28888888888889
sim_time: 111.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0004593097970382813
- -0.0027523687363382493
- 0.010424347165820597
wit_linear_acceleration_xyz:
- 0.03501978243927628
- 0.019053072686686604
- 9.784745287546203
wit_magnetic_field_xyz:
- 3.7695730500030225
- -35.57403201924792
- -31.930331536806914
sim_true_position_xy:
- 61.94412589503212
- -114.270157865321
sim_true_heading: 1.863307574643967
sim_true_latitude: 34.6939699339727
sim_true_longitude: 137.42067604855328
sim_true_wheel_angular_velo:
- 8.292046980729472
- 8.322607161420628
sim_gnss_error_en:
- 0.9655244085641397
- -0.25187603422174015
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.05
- 0.99
sim_perturbation: ''
