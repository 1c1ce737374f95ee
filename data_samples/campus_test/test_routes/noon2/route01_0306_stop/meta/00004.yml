ublox_latitude: 34.6942705
ublox_longitude: 137.4206935
wit_EKF_rpy:
- -0.03706490646492394
- -0.44339627600788384
- -163.19734298404632
whill_local_position_xyz:
- 39.50029163971151
- 54.18110687181435
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5339815576129303
whill_steering: 0.02
whill_throttle: 0.56
whill_LR_wheel_angular_velo:
- 3.5407407407407407
- 3.5333333333333337
sim_time: 77.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00037894912600202094
- -0.0038417712041354454
- -0.00026182055575303426
wit_linear_acceleration_xyz:
- -0.10226002689911445
- -0.006012578292778917
- 9.758226121563375
wit_magnetic_field_xyz:
- -22.547357440676592
- -3.4051970173832573
- -31.25872933032074
sim_true_position_xy:
- 62.26723904760877
- -79.77074760942132
sim_true_heading: -2.8721812462103617
sim_true_latitude: 34.69428092160326
sim_true_longitude: 137.42067957750191
sim_true_wheel_angular_velo:
- 3.529649233623555
- 3.532494820580002
sim_gnss_error_en:
- 1.2792546705814454
- -1.1605429070663518
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.56
sim_perturbation: ''
