ublox_latitude: 34.6942674
ublox_longitude: 137.4206997
wit_EKF_rpy:
- 0.029180452968245413
- 0.07127815956229684
- -162.98549709926033
whill_local_position_xyz:
- 39.51118484397825
- 54.48955327633251
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5376307361220156
whill_steering: 0.02
whill_throttle: 0.93
whill_LR_wheel_angular_velo:
- 4.7481481481481485
- 4.7555555555555555
sim_time: 78.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.000530399660899384
- -0.0017865536476018647
- 0.01056205322756335
wit_linear_acceleration_xyz:
- 0.42119332660718833
- 0.01309447920813785
- 9.758538995694476
wit_magnetic_field_xyz:
- -22.550585609257226
- -3.701624095172172
- -31.615375490893204
sim_true_position_xy:
- 62.3484581905404
- -80.06328193334384
sim_true_heading: -2.868664398965212
sim_true_latitude: 34.69427828460947
sim_true_longitude: 137.4206804638967
sim_true_wheel_angular_velo:
- 4.722360352896299
- 4.75978275454527
sim_gnss_error_en:
- 1.7582242597026734
- -1.2070688358937096
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.93
sim_perturbation: ''
