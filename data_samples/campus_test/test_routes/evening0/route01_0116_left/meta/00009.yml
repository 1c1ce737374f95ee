ublox_latitude: 34.6947516
ublox_longitude: 137.4205446
wit_EKF_rpy:
- -0.13774644589360904
- -0.18237366128493027
- 116.87378509030148
whill_local_position_xyz:
- 36.47044842743952
- 0.1614434710626625
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.15780013980506485
whill_steering: 0.35
whill_throttle: 0.8
whill_LR_wheel_angular_velo:
- 6.274074074074075
- 6.9185185185185185
sim_time: 31.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0020058698591657936
- -0.0016630859285867584
- 0.2196079865226572
wit_linear_acceleration_xyz:
- -0.04653051827200032
- 0.1959536267278139
- 9.81679513462666
wit_magnetic_field_xyz:
- -1.9349627244928753
- -34.774869056100215
- -31.5327263979855
sim_true_position_xy:
- 48.710235471946
- -27.36369182790627
sim_true_heading: 2.0382744543001596
sim_true_latitude: 34.694753334648084
sim_true_longitude: 137.42053162094123
sim_true_wheel_angular_velo:
- 6.244681077801866
- 6.9687512336599715
sim_gnss_error_en:
- 1.1859836483460489
- -0.18922696110751955
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.35
- 0.8
sim_perturbation: ''
