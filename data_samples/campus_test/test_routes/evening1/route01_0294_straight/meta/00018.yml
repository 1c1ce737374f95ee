ublox_latitude: 34.6942735
ublox_longitude: 137.420676
wit_EKF_rpy:
- -0.03017494922585246
- 0.2056516685269012
- -161.73741526874147
whill_local_position_xyz:
- 39.83561742088224
- 54.336277745599055
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5805305349233834
whill_steering: 0.0
whill_throttle: 0.0
whill_LR_wheel_angular_velo:
- 0.8666666666666667
- 0.8814814814814815
sim_time: 78.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.001835466814103916
- 0.003089712835242259
- 0.004836373694360534
wit_linear_acceleration_xyz:
- -0.24637668417152223
- -0.004551308644789328
- 9.825155106619423
wit_magnetic_field_xyz:
- -22.656689875305535
- -2.326349526979047
- -31.30680006886528
sim_true_position_xy:
- 62.19674366936019
- -79.69771273593281
sim_true_heading: -2.819262419031793
sim_true_latitude: 34.69428157996497
sim_true_longitude: 137.4206788081288
sim_true_wheel_angular_velo:
- 0.8569343056835652
- 0.8708794810209881
sim_gnss_error_en:
- -0.2591713170112995
- -0.901562626451377
sim_target_speed: 0.0
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.0
sim_perturbation: ''
