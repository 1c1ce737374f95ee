ublox_latitude: 34.6941059
ublox_longitude: 137.4207105
wit_EKF_rpy:
- -0.23770921984973434
- 0.016520417009209278
- 20.77421883904533
whill_local_position_xyz:
- 10.223492220173059
- 11.095811118091925
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6848007277372201
whill_steering: -0.06
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.207407407407407
- 8.296296296296296
sim_time: 20.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0006755855181698953
- 0.0033988624305449204
- -0.00565608978363072
wit_linear_acceleration_xyz:
- -0.03617386419610796
- -0.04654506617033477
- 9.851387209818524
wit_magnetic_field_xyz:
- 40.558578284993445
- -12.086921860956336
- -31.262002201412994
sim_true_position_xy:
- 65.04583946481335
- -99.12051048283132
sim_true_heading: 0.3459418992759007
sim_true_latitude: 34.69410649708008
sim_true_longitude: 137.42070990133868
sim_true_wheel_angular_velo:
- 8.248140459618744
- 8.228331706880729
sim_gnss_error_en:
- 0.05693856178429302
- -0.06920407612911718
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.06
- 1.0
sim_perturbation: ''
