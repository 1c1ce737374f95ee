ublox_latitude: 34.6947532
ublox_longitude: 137.4205536
wit_EKF_rpy:
- 0.035930409583355506
- -0.3287843464459138
- 107.34178568064863
whill_local_position_xyz:
- 34.9733717343765
- 0.09032387283847124
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.008758349146083966
whill_steering: 0.07
whill_throttle: 0.8
whill_LR_wheel_angular_velo:
- 6.740740740740741
- 6.7481481481481485
sim_time: 29.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002470185857894399
- -0.0021518629083434795
- 0.01800833903890156
wit_linear_acceleration_xyz:
- 0.0008666672892095328
- 0.026692119922903813
- 9.832338903286416
wit_magnetic_field_xyz:
- 2.8750060331528347
- -36.16864848590858
- -31.996258917837547
sim_true_position_xy:
- 50.11518142922118
- -26.839627240832822
sim_true_heading: 1.8715020729332847
sim_true_latitude: 34.69475805864931
sim_true_longitude: 137.42054695447843
sim_true_wheel_angular_velo:
- 6.726351673494327
- 6.793207863309111
sim_gnss_error_en:
- 0.6088905447201874
- -0.5427328031720464
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.07
- 0.8
sim_perturbation: ''
