ublox_latitude: 34.6941298
ublox_longitude: 137.420705
wit_EKF_rpy:
- 0.18463439147145103
- 0.16451468381879142
- 16.58961367842629
whill_local_position_xyz:
- 9.941734774440471
- 14.257634891426639
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6121737017641262
whill_steering: 0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.296296296296296
- 8.244444444444445
sim_time: 22.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0008496701419862993
- -0.0010389188598692628
- -0.011473185221555058
wit_linear_acceleration_xyz:
- -0.017102512209096452
- 0.01709516865316796
- 9.825923545437917
wit_magnetic_field_xyz:
- 41.416197455732096
- -9.624829893850137
- -31.130260833572134
sim_true_position_xy:
- 64.08445233926918
- -96.05585741690528
sim_true_heading: 0.27197615848559753
sim_true_latitude: 34.69413412280882
sim_true_longitude: 137.42069940912432
sim_true_wheel_angular_velo:
- 8.298538050431299
- 8.259879915241594
sim_gnss_error_en:
- 0.5120357106407607
- -0.47956375006313967
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.99
sim_perturbation: ''
