ublox_latitude: 34.6941708
ublox_longitude: 137.4206825
wit_EKF_rpy:
- -0.1523912886736258
- 0.26922311364962054
- 18.71410666404601
whill_local_position_xyz:
- 9.711442646480014
- 18.190590668033636
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6458829260043375
whill_steering: -0.05
whill_throttle: 0.96
whill_LR_wheel_angular_velo:
- 8.125925925925927
- 8.11111111111111
sim_time: 25.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00022435205998797047
- 0.004199792890094774
- -0.03851456293360863
wit_linear_acceleration_xyz:
- -0.035148324676306276
- -0.07211558707695938
- 9.844777128838729
wit_magnetic_field_xyz:
- 41.403099529032005
- -11.7982938191539
- -31.80847595472972
sim_true_position_xy:
- 62.92174701610632
- -92.34754043675288
sim_true_heading: 0.3067335985870052
sim_true_latitude: 34.69416755072136
sim_true_longitude: 137.42068671979035
sim_true_wheel_angular_velo:
- 8.160960732068533
- 8.030262916337975
sim_gnss_error_en:
- -0.38652882651443615
- 0.3595296486455398
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.05
- 0.96
sim_perturbation: ''
