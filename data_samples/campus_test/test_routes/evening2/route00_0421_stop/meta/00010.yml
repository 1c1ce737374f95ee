ublox_latitude: 34.694851
ublox_longitude: 137.4207927
wit_EKF_rpy:
- 0.15932413163062278
- -0.09940545672051414
- -71.20165504463624
whill_local_position_xyz:
- 36.70159357509361
- 89.22816916994621
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.08864657762088697
whill_steering: 0.0
whill_throttle: 0.4
whill_LR_wheel_angular_velo:
- 0.674074074074074
- 0.7037037037037037
sim_time: 107.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0003089983075651623
- -0.0004814779126756551
- -0.0034755275717598144
wit_linear_acceleration_xyz:
- 0.25036008256471837
- 0.027250319300108045
- 9.813909129338104
wit_magnetic_field_xyz:
- 16.49197079411194
- 22.130290573376204
- -30.732562026015305
sim_true_position_xy:
- 72.60042968636246
- -16.406650166749785
sim_true_heading: -1.2429132498213638
sim_true_latitude: 34.69485210315957
sim_true_longitude: 137.42079235820245
sim_true_wheel_angular_velo:
- 0.6923230723819159
- 0.6930751148292668
sim_gnss_error_en:
- 0.028100574691891644
- -0.12005508010415378
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.4
sim_perturbation: ''
