ublox_latitude: 34.6942081
ublox_longitude: 137.4206809
wit_EKF_rpy:
- 0.1810514999884316
- 0.2799463741688906
- 18.59460005726918
whill_local_position_xyz:
- 9.368291210988938
- 22.530720097984926
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.646198145047341
whill_steering: -0.01
whill_throttle: 0.89
whill_LR_wheel_angular_velo:
- 8.02962962962963
- 7.985185185185186
sim_time: 29.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0016834418743525029
- -0.0013793417015033368
- -0.015468949282322704
wit_linear_acceleration_xyz:
- -0.09231700304300194
- 0.011575982902304209
- 9.797805201974647
wit_magnetic_field_xyz:
- 40.90727711745554
- -11.428740218351043
- -31.634220836141626
sim_true_position_xy:
- 61.63575656934698
- -88.11835966657299
sim_true_heading: 0.3049440099509666
sim_true_latitude: 34.69420567385643
sim_true_longitude: 137.42067268496578
sim_true_wheel_angular_velo:
- 8.04936733116103
- 7.994880654822693
sim_gnss_error_en:
- 0.7548073513263867
- 0.27414615851068386
sim_target_speed: 1.114271120916646
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.89
sim_perturbation: ''
