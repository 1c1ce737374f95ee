ublox_latitude: 34.6939741
ublox_longitude: 137.4206728
wit_EKF_rpy:
- 0.020358001372297343
- -0.05660206043458649
- 108.42263596927626
whill_local_position_xyz:
- 52.222732728428404
- 86.44537427400678
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.03307884277708116
whill_steering: -0.05
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.177777777777779
- 8.25925925925926
sim_time: 113.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0012171754222646588
- -0.0009729692525737362
- 0.012000178135675036
wit_linear_acceleration_xyz:
- 0.009673977592676254
- 0.018897685079540504
- 9.792538780532892
wit_magnetic_field_xyz:
- 3.4249482762378296
- -35.97872403668779
- -31.331661859348706
sim_true_position_xy:
- 61.56851038272872
- -114.38437985440059
sim_true_heading: 1.8747700942792473
sim_true_latitude: 34.69396890436535
sim_true_longitude: 137.42067194913568
sim_true_wheel_angular_velo:
- 8.208766373227125
- 8.244859782530066
sim_gnss_error_en:
- 0.08110075941479149
- 0.5779672641200226
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.05
- 0.99
sim_perturbation: ''
