ublox_latitude: 34.6946906
ublox_longitude: 137.4205225
wit_EKF_rpy:
- 0.16336919758206447
- 0.08721431700378186
- -162.03264220259072
whill_local_position_xyz:
- 38.751476144257964
- 5.521094022505006
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5365377728654614
whill_steering: -0.05
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.377777777777778
- 8.066666666666666
sim_time: 39.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.004215343767128616
- -0.003262098540707307
- -0.0808496293275262
wit_linear_acceleration_xyz:
- 0.018465233487840196
- -0.07326540703902189
- 9.767607875969286
wit_magnetic_field_xyz:
- -23.26012351449248
- -2.8058357589175893
- -31.431126525079744
sim_true_position_xy:
- 48.14775750936031
- -33.435729331920754
sim_true_heading: -2.855196582133918
sim_true_latitude: 34.69469859957998
sim_true_longitude: 137.42052548174047
sim_true_wheel_angular_velo:
- 8.380053269340541
- 8.118980647889106
sim_gnss_error_en:
- -0.269658532100731
- -0.8900988709748462
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.05
- 1.0
sim_perturbation: ''
