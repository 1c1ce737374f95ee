ublox_latitude: 34.6957663
ublox_longitude: 137.4186051
wit_EKF_rpy:
- -0.007427480075293612
- 0.1736206287194048
- 113.64590842354572
whill_local_position_xyz:
- 2.427125948098233
- 0.03774311088422127
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.019254540659497582
whill_steering: 0.04
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 7.02962962962963
- 7.044444444444444
sim_time: 3.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0020263037935827587
- -0.00021382869170654458
- 0.009061246200220372
wit_linear_acceleration_xyz:
- 0.014677587428319143
- 0.0064667807091612385
- 9.823199319021167
wit_magnetic_field_xyz:
- -1.0526395257262557
- -37.32547301928501
- -31.440227617820312
sim_true_position_xy:
- -128.0499006477384
- 86.80123597687034
sim_true_heading: 1.997123442360861
sim_true_latitude: 34.69578244324016
sim_true_longitude: 137.41860245283726
sim_true_wheel_angular_velo:
- 7.019677914821811
- 7.037644401955423
sim_gnss_error_en:
- 0.2446446435327528
- -1.7952517228141918
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
