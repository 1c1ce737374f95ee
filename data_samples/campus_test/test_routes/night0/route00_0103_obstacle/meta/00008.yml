ublox_latitude: 34.6941912
ublox_longitude: 137.4206731
wit_EKF_rpy:
- -0.26567258547666944
- -0.029268224104926754
- 15.745921757212226
whill_local_position_xyz:
- 9.618586542401912
- 20.625769625048296
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5933710278096778
whill_steering: 0.05
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.118518518518519
- 8.251851851851852
sim_time: 27.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0005891639210719534
- 0.0040398745176075425
- 0.013707887272295022
wit_linear_acceleration_xyz:
- -0.00608196522232508
- -0.027921015047064058
- 9.845001535556824
wit_magnetic_field_xyz:
- 41.25274442744221
- -9.663486310867974
- -31.725789692145955
sim_true_position_xy:
- 62.27385348640723
- -90.00433368865123
sim_true_heading: 0.25433059722276097
sim_true_latitude: 34.69418867310334
sim_true_longitude: 137.42067964893704
sim_true_wheel_angular_velo:
- 8.14111043002338
- 8.183228621568798
sim_gnss_error_en:
- -0.5995897456808145
- 0.2809203084111628
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.05
- 0.98
sim_perturbation: ''
