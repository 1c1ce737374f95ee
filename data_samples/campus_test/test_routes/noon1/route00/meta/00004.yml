ublox_latitude: 34.695779
ublox_longitude: 137.4186345
wit_EKF_rpy:
- 0.13808563203536905
- 0.03235124009459966
- 113.90643292787765
whill_local_position_xyz:
- 0.27427755057664044
- -0.00031771182082724746
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.0018527500820783658
whill_steering: 0.01
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 4.02962962962963
- 4.037037037037037
sim_time: 1.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0024132899088449697
- -0.0006343442589530025
- 0.0003336612435645416
wit_linear_acceleration_xyz:
- 0.672225707379906
- 0.023066613369911657
- 9.832984540206537
wit_magnetic_field_xyz:
- 0.03401024884259862
- -35.47771740115375
- -32.239515760926096
sim_true_position_xy:
- -126.09851746191265
- 87.6831756654516
sim_true_heading: 1.9763807191682998
sim_true_latitude: 34.69579039353948
sim_true_longitude: 137.4186237502625
sim_true_wheel_angular_velo:
- 4.053670763910892
- 4.048931774738192
sim_gnss_error_en:
- 0.9845339990049498
- -1.264630642594907
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
