ublox_latitude: 34.694182
ublox_longitude: 137.4206799
wit_EKF_rpy:
- -0.27985861900544434
- -0.1498263264818983
- 16.307429567132253
whill_local_position_xyz:
- 9.646749749479836
- 19.4025172037677
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6028668117764986
whill_steering: 0.0
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.11111111111111
- 8.081481481481482
sim_time: 26.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0003066774743882951
- 0.003001250297741344
- -0.03533966380922522
wit_linear_acceleration_xyz:
- 0.014655798268152397
- -0.09006405821163814
- 9.853503166422819
wit_magnetic_field_xyz:
- 41.07761312851061
- -10.024197237123863
- -31.036056955773407
sim_true_position_xy:
- 62.58138675166103
- -91.18545304624311
sim_true_heading: 0.26370852225378316
sim_true_latitude: 34.694178026133585
sim_true_longitude: 137.42068300522863
sim_true_wheel_angular_velo:
- 8.134798712173126
- 8.020234636886421
sim_gnss_error_en:
- -0.28807814408724264
- 0.4390214298648625
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.98
sim_perturbation: ''
