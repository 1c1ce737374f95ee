ublox_latitude: 34.6941201
ublox_longitude: 137.4207039
wit_EKF_rpy:
- -0.12383053063183216
- 0.02689178653911791
- 19.594089933020513
whill_local_position_xyz:
- 10.125213568723318
- 12.024187317368508
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6630558953676986
whill_steering: -0.06
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.340740740740742
- 8.303703703703704
sim_time: 20.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -8.274765442868367e-05
- 0.0036264924597676678
- -0.04403862112114791
wit_linear_acceleration_xyz:
- -0.015726076048626858
- -0.07486971430764464
- 9.832644483144755
wit_magnetic_field_xyz:
- 41.28810321723828
- -11.49903554501456
- -31.215217888793276
sim_true_position_xy:
- 64.73762404147077
- -98.2416139143196
sim_true_heading: 0.3239777047029171
sim_true_latitude: 34.694114419727214
sim_true_longitude: 137.42070653758532
sim_true_wheel_angular_velo:
- 8.37742070585722
- 8.23475432417512
sim_gnss_error_en:
- -0.24422357248263776
- 0.6341782672809605
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.06
- 0.99
sim_perturbation: ''
