ublox_latitude: 34.6948255
ublox_longitude: 137.4206529
wit_EKF_rpy:
- 0.21554646548221665
- -0.0019849187693260282
- -70.801848787608
whill_local_position_xyz:
- 23.700939426282115
- 88.30244254724836
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.09694285138372842
whill_steering: -0.04
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.200000000000001
- 8.281481481481482
sim_time: 95.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0010383689922838803
- -0.001699791453814555
- -0.01572179019750044
wit_linear_acceleration_xyz:
- -0.010771191991770523
- 0.02124160255835164
- 9.811884188829243
wit_magnetic_field_xyz:
- 16.370228568378316
- 22.334608429706464
- -31.235612626998073
sim_true_position_xy:
- 60.10457113139177
- -20.413281282206064
sim_true_heading: -1.2347646985978606
sim_true_latitude: 34.694815987043846
sim_true_longitude: 137.42065597861415
sim_true_wheel_angular_velo:
- 8.297828946874482
- 8.255122049463182
sim_gnss_error_en:
- -0.2852764792225952
- 1.0600183651462904
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 1.0
sim_perturbation: ''
