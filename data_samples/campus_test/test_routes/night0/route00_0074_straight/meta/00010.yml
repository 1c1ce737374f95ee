ublox_latitude: 34.6941185
ublox_longitude: 137.4207081
wit_EKF_rpy:
- -0.1009364891750209
- -0.05897853299912036
- 18.92205223602926
whill_local_position_xyz:
- 10.098329906991124
- 12.334634821892793
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6511781024528502
whill_steering: -0.05
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.325925925925926
- 8.25925925925926
sim_time: 21.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0012162373581773595
- 0.003908531937675969
- -0.047813968054424574
wit_linear_acceleration_xyz:
- -0.034296366785049014
- -0.07551630847866589
- 9.858517716038117
wit_magnetic_field_xyz:
- 41.26787847421108
- -11.094224554128333
- -31.600521939175017
sim_true_position_xy:
- 64.64030650019643
- -97.9461340837833
sim_true_heading: 0.31212974708190533
sim_true_latitude: 34.694117083273916
sim_true_longitude: 137.42070547549758
sim_true_wheel_angular_velo:
- 8.366713805930658
- 8.207236531560618
sim_gnss_error_en:
- 0.23905608999142666
- 0.156597327708848
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.05
- 0.99
sim_perturbation: ''
