ublox_latitude: 34.6945084
ublox_longitude: 137.420558
wit_EKF_rpy:
- 0.0037205742222905596
- 0.2272580314604362
- 16.71012646266859
whill_local_position_xyz:
- 7.405495602847968
- 59.041012639206784
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.637055888235208
whill_steering: -0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.333333333333334
- 8.311111111111112
sim_time: 58.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00118274252040775
- 0.0020004662455970794
- -0.025533247039279765
wit_linear_acceleration_xyz:
- -0.0057372030426404725
- -0.03035463310773046
- 9.850323349148278
wit_magnetic_field_xyz:
- 40.691814509924384
- -9.821097544526495
- -33.1768629151246
sim_true_position_xy:
- 50.95275087537963
- -53.249762698594324
sim_true_heading: 0.30745350616506784
sim_true_latitude: 34.694519990037755
sim_true_longitude: 137.42055609407532
sim_true_wheel_angular_velo:
- 8.340191583082067
- 8.258987593601855
sim_gnss_error_en:
- 0.17869301034445084
- -1.287295774319676
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.99
sim_perturbation: ''
