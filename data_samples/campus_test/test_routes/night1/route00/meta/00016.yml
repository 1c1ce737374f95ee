ublox_latitude: 34.6957839
ublox_longitude: 137.4185894
wit_EKF_rpy:
- -0.04737100833706538
- 0.28996058486743254
- 114.34357674262675
whill_local_position_xyz:
- 3.2359321362604714
- -0.029601730260346217
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.008538706549225953
whill_steering: 0.18
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.074074074074074
- 7.340740740740741
sim_time: 4.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001481610644624353
- 0.0023374660007674884
- 0.06238224638153205
wit_linear_acceleration_xyz:
- 0.005703409492676563
- 0.060797578802659305
- 9.85062231605754
wit_magnetic_field_xyz:
- -0.28853296567452247
- -35.49276150502357
- -32.766588851794864
sim_true_position_xy:
- -128.81378283310957
- 86.54119020004583
sim_true_heading: 1.9878374168361947
sim_true_latitude: 34.695780099017156
sim_true_longitude: 137.41859411580384
sim_true_wheel_angular_velo:
- 7.082554803746617
- 7.296713427011837
sim_gnss_error_en:
- -0.43144811510608894
- 0.42561979320540444
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
