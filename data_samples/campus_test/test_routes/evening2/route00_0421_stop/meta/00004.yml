ublox_latitude: 34.6948583
ublox_longitude: 137.420796
wit_EKF_rpy:
- -0.023604843974434086
- 0.13696283460772524
- -71.24639074991505
whill_local_position_xyz:
- 36.56877771024531
- 89.21643372535316
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.08734640804089203
whill_steering: 0.0
whill_throttle: 0.0
whill_LR_wheel_angular_velo:
- 1.488888888888889
- 1.5407407407407407
sim_time: 106.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00044475304729728234
- -0.001010815342301014
- 0.000807925736951369
wit_linear_acceleration_xyz:
- -0.4234340904482222
- -0.0031463971724442763
- 9.803183555927143
wit_magnetic_field_xyz:
- 16.188660900488717
- 22.30619468224242
- -30.41956375159359
sim_true_position_xy:
- 72.47073939207822
- -16.450660942675103
sim_true_heading: -1.2444900704699307
sim_true_latitude: 34.69485170644296
sim_true_longitude: 137.42079094276397
sim_true_wheel_angular_velo:
- 1.51539004042134
- 1.5245517929943826
sim_gnss_error_en:
- 0.46726990452812067
- 0.7363661571647527
sim_target_speed: 0.0
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.0
sim_perturbation: ''
