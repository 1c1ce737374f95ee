ublox_latitude: 34.6942761
ublox_longitude: 137.4206742
wit_EKF_rpy:
- 0.12890965128702248
- -0.07482941597316947
- -162.10399670909854
whill_local_position_xyz:
- 39.83683657893894
- 54.14950425646781
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5741814398539802
whill_steering: 0.0
whill_throttle: 0.0
whill_LR_wheel_angular_velo:
- 3.0296296296296297
- 3.0074074074074075
sim_time: 77.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0005575239145994723
- 0.0018532413815101584
- 0.017063375167118165
wit_linear_acceleration_xyz:
- -0.776081723641733
- 0.02974740873591967
- 9.806227032302502
wit_magnetic_field_xyz:
- -23.145811483532942
- -2.2415728896447016
- -31.05270076250726
sim_true_position_xy:
- 62.136004958939495
- -79.5138580200964
sim_true_heading: -2.8257739695053163
sim_true_latitude: 34.69428323728814
sim_true_longitude: 137.42067814524705
sim_true_wheel_angular_velo:
- 2.9909946188500833
- 3.0396680633796276
sim_gnss_error_en:
- -0.3647705816924778
- -0.7903876303842258
sim_target_speed: 0.0
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.0
sim_perturbation: ''
