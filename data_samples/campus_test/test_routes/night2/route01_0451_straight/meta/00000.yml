ublox_latitude: 34.6939752
ublox_longitude: 137.4206894
wit_EKF_rpy:
- -0.015859114601713707
- 0.2313570844588704
- 106.19017535744678
whill_local_position_xyz:
- 50.99284148977579
- 86.50493669735818
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.0725389676160193
whill_steering: 0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.05925925925926
- 8.333333333333334
sim_time: 112.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0023747176653704906
- -0.0013144333572751518
- 0.06511127595576306
wit_linear_acceleration_xyz:
- -0.017233780658890377
- 0.07799276342732175
- 9.771259322059318
wit_magnetic_field_xyz:
- 4.618357979957002
- -35.187985248138055
- -31.16157437696001
sim_true_position_xy:
- 62.74879652528722
- -114.03394964493286
sim_true_heading: 1.8352703980436278
sim_true_latitude: 34.693972063172865
sim_true_longitude: 137.42068483062087
sim_true_wheel_angular_velo:
- 8.089197768122796
- 8.29595622401571
sim_gnss_error_en:
- 0.42051292378548344
- 0.34810206220011963
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.99
sim_perturbation: ''
