ublox_latitude: 34.6939729
ublox_longitude: 137.4206613
wit_EKF_rpy:
- 0.08871122852304601
- -0.020217836885818217
- 108.1211247245984
whill_local_position_xyz:
- 52.84009955071932
- 86.42444513093837
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.03785537336584334
whill_steering: -0.06
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.251851851851852
- 8.244444444444445
sim_time: 114.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0030061209797966294
- -0.0008749276008832784
- -0.0273790456940608
wit_linear_acceleration_xyz:
- 0.01456820618510666
- -0.018115710485467954
- 9.797126794204942
wit_magnetic_field_xyz:
- 3.1164152356135535
- -35.18323084490069
- -31.410453094548874
sim_true_position_xy:
- 60.97911384313931
- -114.56878059849645
sim_true_heading: 1.870103068920515
sim_true_latitude: 34.693967242159026
sim_true_longitude: 137.42066551654034
sim_true_wheel_angular_velo:
- 8.282764232910486
- 8.197081777460005
sim_gnss_error_en:
- -0.38459652036580183
- 0.6268813396829396
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.06
- 1.0
sim_perturbation: ''
