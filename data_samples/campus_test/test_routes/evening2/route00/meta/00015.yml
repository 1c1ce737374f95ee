ublox_latitude: 34.6957996
ublox_longitude: 137.418602
wit_EKF_rpy:
- -0.020926727320588416
- -0.24459043141800524
- 114.39779296946027
whill_local_position_xyz:
- 2.9485508039179438
- 0.021354923448434284
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.02433579512265438
whill_steering: 0.09
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.02962962962963
- 7.2444444444444445
sim_time: 3.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -9.440174661154725e-05
- -0.0023867629644344483
- 0.025103433070796925
wit_linear_acceleration_xyz:
- 0.019570359840770064
- 0.025395031108853758
- 9.789932696307732
wit_magnetic_field_xyz:
- -0.8055043553246445
- -35.579295727611886
- -31.584416769027964
sim_true_position_xy:
- -128.546554387606
- 86.60396073927545
sim_true_heading: 2.0023086271087163
sim_true_latitude: 34.69578066488239
sim_true_longitude: 137.41859703234746
sim_true_wheel_angular_velo:
- 7.12309750066248
- 7.220076335807548
sim_gnss_error_en:
- 0.4552952387721573
- 2.103200281041131
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
