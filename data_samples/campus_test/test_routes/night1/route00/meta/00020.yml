ublox_latitude: 34.6957771
ublox_longitude: 137.4185766
wit_EKF_rpy:
- 0.09009314798536296
- -0.41405270136679073
- 122.63601072579613
whill_local_position_xyz:
- 4.3155934372192695
- 0.04466692736380648
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.1554707976435267
whill_steering: 0.35
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.82962962962963
- 7.6000000000000005
sim_time: 5.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0022920147513910355
- 0.0019352617882310407
- 0.22517606929235515
wit_linear_acceleration_xyz:
- 0.015404305039192153
- 0.25999956068823954
- 9.819099626820966
wit_magnetic_field_xyz:
- -5.12590632085551
- -33.855361933817235
- -33.19908813951482
sim_true_position_xy:
- -129.7737576794176
- 86.04491245071138
sim_true_heading: 2.1348456075448965
sim_true_latitude: 34.69577562530607
sim_true_longitude: 137.41858363863582
sim_true_wheel_angular_velo:
- 6.851487352267573
- 7.588268958419723
sim_gnss_error_en:
- -0.6437766675087955
- 0.16289822264156117
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
