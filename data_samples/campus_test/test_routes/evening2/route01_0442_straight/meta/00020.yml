ublox_latitude: 34.6939656
ublox_longitude: 137.4206079
wit_EKF_rpy:
- 0.06328884127915568
- 0.06136647792626678
- 105.83390738412346
whill_local_position_xyz:
- 55.654792087467406
- 87.28561390899253
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.025688167532597964
whill_steering: -0.02
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.355555555555556
- 8.25925925925926
sim_time: 115.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002218511582509691
- 0.002068719522990758
- 0.008689928125580221
wit_linear_acceleration_xyz:
- -0.010469615341436466
- 0.021294173629777854
- 9.775111707975336
wit_magnetic_field_xyz:
- 4.676158961652078
- -35.16853935054829
- -31.844370407813066
sim_true_position_xy:
- 55.88309539885338
- -115.73498316725977
sim_true_heading: 1.8369730892142728
sim_true_latitude: 34.69395672996292
sim_true_longitude: 137.42060989931247
sim_true_wheel_angular_velo:
- 8.249440590640232
- 8.273784693623178
sim_gnss_error_en:
- -0.1795654812461686
- 0.9878744558446299
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 1.0
sim_perturbation: ''
