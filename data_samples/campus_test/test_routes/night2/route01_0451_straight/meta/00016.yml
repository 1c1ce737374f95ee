ublox_latitude: 34.6939637
ublox_longitude: 137.4206322
wit_EKF_rpy:
- -0.05666149478461017
- -0.17737922928698222
- 100.74598813194453
whill_local_position_xyz:
- 55.90834446897633
- 86.09735704414052
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.16512323617473892
whill_steering: 0.04
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.207407407407407
- 8.22962962962963
sim_time: 116.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0026836880215210515
- -0.0009732443819731978
- -0.010084989223572982
wit_linear_acceleration_xyz:
- -0.003002086016552101
- -0.021607375382351704
- 9.797348109916015
wit_magnetic_field_xyz:
- 7.1369321976265665
- -35.8519852091542
- -31.680427176460988
sim_true_position_xy:
- 57.97619273349284
- -115.27761271927953
sim_true_heading: 1.7441347441619346
sim_true_latitude: 34.693960852715925
sim_true_longitude: 137.42063274307895
sim_true_wheel_angular_velo:
- 8.245896110732428
- 8.21871138732772
sim_gnss_error_en:
- -0.05350435053901299
- 0.32085355375368835
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.99
sim_perturbation: ''
