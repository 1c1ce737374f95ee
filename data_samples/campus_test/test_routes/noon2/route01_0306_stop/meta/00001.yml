ublox_latitude: 34.6942771
ublox_longitude: 137.4206938
wit_EKF_rpy:
- -0.12735280222087683
- 0.12599450695562808
- -162.99097109603318
whill_local_position_xyz:
- 39.48344896285092
- 53.70723970809156
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.537325400475578
whill_steering: 0.0
whill_throttle: 0.16
whill_LR_wheel_angular_velo:
- 6.044444444444444
- 5.955555555555556
sim_time: 76.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0005595123622715149
- -0.002914817823481125
- -0.009817961004884974
wit_linear_acceleration_xyz:
- -0.2770779149815551
- -0.02981437315493308
- 9.787214984297641
wit_magnetic_field_xyz:
- -22.832930420841787
- -3.700335825371722
- -30.765759867600938
sim_true_position_xy:
- 62.138207974886754
- -79.30573096531934
sim_true_heading: -2.868873760205355
sim_true_latitude: 34.69428511340535
sim_true_longitude: 137.4206781693058
sim_true_wheel_angular_velo:
- 5.990541704383366
- 5.962414032646435
sim_gnss_error_en:
- 1.430430773415232
- -0.8935336677415486
sim_target_speed: 0.0
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.16
sim_perturbation: ''
