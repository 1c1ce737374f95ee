ublox_latitude: 34.69484
ublox_longitude: 137.4206999
wit_EKF_rpy:
- 0.16839929014765098
- 0.15310799799440772
- -72.18076899140128
whill_local_position_xyz:
- 28.3266133005429
- 88.61664058213003
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.07147551969907213
whill_steering: 0.02
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.133333333333333
- 8.325925925925926
sim_time: 98.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0012112559381567522
- -0.0013789673745517133
- 0.014743626524367236
wit_linear_acceleration_xyz:
- 0.007104327411858411
- 0.05089454748540116
- 9.815302216310345
wit_magnetic_field_xyz:
- 15.637360889379549
- 21.57739779916575
- -30.799426842255404
sim_true_position_xy:
- 64.54477848343231
- -19.00556012239068
sim_true_heading: -1.2601839129591148
sim_true_latitude: 34.694828676377114
sim_true_longitude: 137.42070443894704
sim_true_wheel_angular_velo:
- 8.226669179966807
- 8.279531425815524
sim_gnss_error_en:
- -0.41662207383750605
- 1.257513258000588
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.97
sim_perturbation: ''
