ublox_latitude: 34.6940913
ublox_longitude: 137.4207232
wit_EKF_rpy:
- 0.078793319834696
- -0.040115371083472254
- 22.210134901214712
whill_local_position_xyz:
- 10.309097097553305
- 10.20322199806962
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6781303442944127
whill_steering: -0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.200000000000001
- 8.22962962962963
sim_time: 19.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001985275853805907
- -0.0006558349030558845
- 0.01874582709937571
wit_linear_acceleration_xyz:
- -0.004240965533635736
- 0.035947500845081456
- 9.812445929455821
wit_magnetic_field_xyz:
- 41.138514890000415
- -12.621396344465834
- -31.495795041279045
sim_true_position_xy:
- 65.34480102912293
- -99.94463129271091
sim_true_heading: 0.34083375928507653
sim_true_latitude: 34.69409906819796
sim_true_longitude: 137.42071316410033
sim_true_wheel_angular_velo:
- 8.200434705536964
- 8.247869366083377
sim_gnss_error_en:
- 0.9150444059484584
- -0.8664361953783255
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 0.99
sim_perturbation: ''
