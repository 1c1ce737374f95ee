ublox_latitude: 34.6948072
ublox_longitude: 137.4206414
wit_EKF_rpy:
- 0.07309301896927334
- -0.0010747052273576462
- -70.61727361293069
whill_local_position_xyz:
- 22.278411628477063
- 88.75763570383644
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.1094150525454791
whill_steering: -0.06
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.340740740740742
- 8.096296296296297
sim_time: 95.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0007809290376301984
- -0.003209682073568976
- -0.03775603806740896
wit_linear_acceleration_xyz:
- -0.02203783915492825
- -0.03504250109665756
- 9.830009851009352
wit_magnetic_field_xyz:
- 17.32468898591512
- 23.026008888765816
- -31.717981760686808
sim_true_position_xy:
- 58.91606480117584
- -20.78295358303493
sim_true_heading: -1.231421379850559
sim_true_latitude: 34.69481265478045
sim_true_longitude: 137.42064300728316
sim_true_wheel_angular_velo:
- 8.284198503934874
- 8.156993906537924
sim_gnss_error_en:
- -0.15129548174212948
- -0.605081503075783
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.06
- 1.0
sim_perturbation: ''
