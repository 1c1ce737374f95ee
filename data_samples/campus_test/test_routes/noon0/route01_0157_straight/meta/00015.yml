ublox_latitude: 34.694658
ublox_longitude: 137.420536
wit_EKF_rpy:
- 0.03208670196555351
- 0.1256070650915918
- -159.60989449155176
whill_local_position_xyz:
- 38.98347716745848
- 9.537751057296495
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5786749581603556
whill_steering: -0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.214814814814815
- 8.274074074074074
sim_time: 43.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.004363181149612537
- -0.002421325030505848
- 0.04392424654677122
wit_linear_acceleration_xyz:
- -0.02146778349644565
- 0.058375001779044915
- 9.79253217638201
wit_magnetic_field_xyz:
- -22.99900643822128
- -1.096029271452339
- -31.666249964103354
sim_true_position_xy:
- 49.20012200960473
- -37.33579234915406
sim_true_heading: -2.8117861753479567
sim_true_latitude: 34.694663443238454
sim_true_longitude: 137.42053696695655
sim_true_wheel_angular_velo:
- 8.209178563958659
- 8.343250439648747
sim_gnss_error_en:
- -0.09310151630122304
- -0.6021341496196769
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.99
sim_perturbation: ''
