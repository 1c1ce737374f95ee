ublox_latitude: 34.6940485
ublox_longitude: 137.4207312
wit_EKF_rpy:
- 0.04752978917817321
- 0.1452718233207523
- 16.090937927425376
whill_local_position_xyz:
- 10.454249699744933
- 6.181320529941236
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5788292059890083
whill_steering: 0.01
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.348148148148148
- 8.170370370370371
sim_time: 16.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0015199063092336672
- -0.002774802884942835
- -0.05996865956484264
wit_linear_acceleration_xyz:
- 0.04174335917324157
- -0.06683613453890391
- 9.829826231077144
wit_magnetic_field_xyz:
- 41.68043819915019
- -9.612545764572188
- -31.501376220261697
sim_true_position_xy:
- 66.41564228613002
- -103.8238480236656
sim_true_heading: 0.24099184327697332
sim_true_latitude: 34.69406409974852
sim_true_longitude: 137.42072485080848
sim_true_wheel_angular_velo:
- 8.352642874194636
- 8.159234420117595
sim_gnss_error_en:
- 0.5799484214211519
- -1.727825491430109
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 1.0
sim_perturbation: ''
