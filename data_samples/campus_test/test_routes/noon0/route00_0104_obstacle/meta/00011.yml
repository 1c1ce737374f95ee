ublox_latitude: 34.6941973
ublox_longitude: 137.4206848
wit_EKF_rpy:
- 0.11077124759359971
- -0.01586117918281085
- 19.281946341168158
whill_local_position_xyz:
- 9.44333683330357
- 21.61844673426451
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6584217840663298
whill_steering: -0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.155555555555555
- 8.118518518518519
sim_time: 28.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0017177193850755517
- -0.00027357386647270407
- -0.006420524450419724
wit_linear_acceleration_xyz:
- 0.0027214171910607855
- 0.010397459155282458
- 9.830632524684841
wit_magnetic_field_xyz:
- 40.28540974913461
- -11.23618052086787
- -31.500354983426615
sim_true_position_xy:
- 61.917197673170605
- -88.99174462773769
sim_true_heading: 0.3173322122707338
sim_true_latitude: 34.694197800895196
sim_true_longitude: 137.42067575651492
sim_true_wheel_angular_velo:
- 8.162043916951761
- 8.134820161574662
sim_gnss_error_en:
- 0.832571369865493
- -0.0520713051616834
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 0.99
sim_perturbation: ''
