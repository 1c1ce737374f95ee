ublox_latitude: 34.6946637
ublox_longitude: 137.420546
wit_EKF_rpy:
- -0.014528445740818716
- 0.3131111849219598
- -163.76797340582016
whill_local_position_xyz:
- 39.0613636559979
- 9.144768486799153
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.540564551438817
whill_steering: 0.05
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.237037037037037
- 8.318518518518518
sim_time: 40.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0026108113532232417
- -0.0037261033220497694
- 0.05399278991568263
wit_linear_acceleration_xyz:
- 0.0019097475619781216
- 0.06751559875130526
- 9.816473629878596
wit_magnetic_field_xyz:
- -22.9834545967083
- -3.106414347304347
- -31.41187783442624
sim_true_position_xy:
- 48.980143919344584
- -36.70329831923889
sim_true_heading: -2.8622691335041677
sim_true_latitude: 34.694669144732394
sim_true_longitude: 137.42053456616645
sim_true_wheel_angular_velo:
- 8.184336932522246
- 8.360984585045614
sim_gnss_error_en:
- 1.0512406295574075
- -0.6026525620038661
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.05
- 0.99
sim_perturbation: ''
