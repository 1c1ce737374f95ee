ublox_latitude: 34.6939774
ublox_longitude: 137.4206606
wit_EKF_rpy:
- 0.10478218283407374
- -0.13609615110615783
- 105.38531549205638
whill_local_position_xyz:
- 50.676303780848826
- 87.61086580255603
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.04421067082403189
whill_steering: -0.04
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.407407407407408
- 8.133333333333333
sim_time: 111.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0024100026610649767
- 0.0017484217095187602
- -0.05758963253526836
wit_linear_acceleration_xyz:
- -0.02122423742179138
- -0.053512048963014966
- 9.775552975369639
wit_magnetic_field_xyz:
- 5.613791569709769
- -35.42108297281736
- -32.212297792640086
sim_true_position_xy:
- 60.72164164569155
- -114.62023392724748
sim_true_heading: 1.8182109243077953
sim_true_latitude: 34.69396677835916
sim_true_longitude: 137.4206627065252
sim_true_wheel_angular_velo:
- 8.32687861178673
- 8.144620927604242
sim_gnss_error_en:
- -0.1912651462074007
- 1.1736223690356247
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 0.99
sim_perturbation: ''
