ublox_latitude: 34.6948077
ublox_longitude: 137.4206432
wit_EKF_rpy:
- 0.153157002675386
- 0.34523287377092926
- -71.24346469022933
whill_local_position_xyz:
- 22.586122017761287
- 88.78980579747197
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.09863293300399577
whill_steering: -0.06
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.4
- 8.133333333333333
sim_time: 95.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0009176258132500695
- -0.003942567135480803
- -0.04553223047034479
wit_linear_acceleration_xyz:
- -0.025804566946960004
- -0.031270629036622526
- 9.81453170104075
wit_magnetic_field_xyz:
- 16.586317821160943
- 23.082240898077043
- -30.926338922399317
sim_true_position_xy:
- 59.208019265114594
- -20.681617800557536
sim_true_heading: -1.242281447246136
sim_true_latitude: 34.69481356823351
sim_true_longitude: 137.42064619366818
sim_true_wheel_angular_velo:
- 8.33365455693666
- 8.184370318982786
sim_gnss_error_en:
- -0.2788098571410686
- -0.6495580517952578
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.06
- 0.99
sim_perturbation: ''
