ublox_latitude: 34.6957979
ublox_longitude: 137.418614
wit_EKF_rpy:
- 0.0285012875746219
- 0.03891664282257216
- 114.9159262293643
whill_local_position_xyz:
- 1.9065524221949417
- 0.0028042601351897854
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0038812736638134315
whill_steering: 0.0
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.007407407407408
- 7.007407407407408
sim_time: 2.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0019970810930397946
- -0.0022982878700114357
- 0.0009153309935857925
wit_linear_acceleration_xyz:
- 0.004459382834602877
- 0.008546926978120465
- 9.79313279122425
wit_magnetic_field_xyz:
- -0.5223605476642211
- -35.945693662239336
- -32.379321365856725
sim_true_position_xy:
- -127.58373138134661
- 87.03981019329605
sim_true_heading: 1.981559062049059
sim_true_latitude: 34.69578459387472
sim_true_longitude: 137.418607540611
sim_true_wheel_angular_velo:
- 7.000829201775647
- 7.008472383905572
sim_gnss_error_en:
- 0.5900842191449963
- 1.4763008174842944
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
