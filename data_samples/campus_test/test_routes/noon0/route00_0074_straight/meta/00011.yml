ublox_latitude: 34.6941138
ublox_longitude: 137.4207127
wit_EKF_rpy:
- 0.1108010674789881
- 0.13996688755875147
- 18.93205699749017
whill_local_position_xyz:
- 10.052472522936744
- 12.398105852463638
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.653807743173373
whill_steering: -0.04
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.296296296296296
- 8.185185185185185
sim_time: 21.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0001777017414209298
- -0.0006563115262018971
- -0.027704592700698808
wit_linear_acceleration_xyz:
- 0.020442735703186336
- -0.015516013553753297
- 9.82511884734961
wit_magnetic_field_xyz:
- 40.78477576861821
- -10.426280092002271
- -31.32285547054938
sim_true_position_xy:
- 64.61807441237849
- -97.84371016095196
sim_true_heading: 0.3134540324739108
sim_true_latitude: 34.69411800655416
sim_true_longitude: 137.42070523286742
sim_true_wheel_angular_velo:
- 8.297900817694476
- 8.198027354567094
sim_gnss_error_en:
- 0.6829107777298169
- -0.4630086386436787
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 1.0
sim_perturbation: ''
