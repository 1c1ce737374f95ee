ublox_latitude: 34.69409
ublox_longitude: 137.4207151
wit_EKF_rpy:
- -0.28208362244471497
- 0.3755497429667157
- 18.422102636587145
whill_local_position_xyz:
- 10.379714403468823
- 9.560018172798044
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6453306887133907
whill_steering: 0.04
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.088888888888889
- 8.362962962962964
sim_time: 18.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0002664933308750172
- 0.004459805512162205
- 0.0609819392823621
wit_linear_acceleration_xyz:
- -0.04232618472300901
- 0.028094023979008155
- 9.847572996320743
wit_magnetic_field_xyz:
- 40.381810979803305
- -10.981975834401295
- -31.581329866898816
sim_true_position_xy:
- 65.5497493309143
- -100.5758057365834
sim_true_heading: 0.30654053829968797
sim_true_latitude: 34.69409337859605
sim_true_longitude: 137.42071540082873
sim_true_wheel_angular_velo:
- 8.10343050412593
- 8.293762343261045
sim_gnss_error_en:
- -0.023455645668097845
- -0.3783162593107166
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.98
sim_perturbation: ''
