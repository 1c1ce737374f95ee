ublox_latitude: 34.6946941
ublox_longitude: 137.420521
wit_EKF_rpy:
- 0.021499800469691206
- 0.04079435422678998
- -160.8671062149132
whill_local_position_xyz:
- 38.74410015257466
- 5.213659890122047
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.557044969627272
whill_steering: -0.08
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.333333333333334
- 8.014814814814816
sim_time: 39.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.004096423134138667
- -0.004333724614180826
- -0.0791592189223127
wit_linear_acceleration_xyz:
- 0.026370292658108464
- -0.0948032912316133
- 9.779606892359704
wit_magnetic_field_xyz:
- -23.385363591030785
- -1.860107067038127
- -31.648139403166635
sim_true_position_xy:
- 48.057559526639615
- -33.14060995340702
sim_true_heading: -2.83470495305063
sim_true_latitude: 34.694701259875295
sim_true_longitude: 137.4205244973419
sim_true_wheel_angular_velo:
- 8.338039864652437
- 8.074345221423465
sim_gnss_error_en:
- -0.32019946664659504
- -0.7964585676769399
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.08
- 1.0
sim_perturbation: ''
