ublox_latitude: 34.694065
ublox_longitude: 137.4207291
wit_EKF_rpy:
- 0.05901617358801804
- 0.36068625219484896
- 15.471090326027124
whill_local_position_xyz:
- 10.462105280048462
- 7.42177908903803
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5646927076378776
whill_steering: 0.08
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.214814814814815
- 8.311111111111112
sim_time: 17.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0024279608850444477
- -0.0011027514944848098
- 0.029937954681609386
wit_linear_acceleration_xyz:
- -0.006323221903483052
- 0.04664277639521247
- 9.829440556343007
wit_magnetic_field_xyz:
- 41.28110811624168
- -9.717730620626964
- -31.7248705806661
sim_true_position_xy:
- 66.1368563516138
- -102.61527545929609
sim_true_heading: 0.2272745363234323
sim_true_latitude: 34.6940749941889
sim_true_longitude: 137.42072180827336
sim_true_wheel_angular_velo:
- 8.212715506892613
- 8.305799356567796
sim_gnss_error_en:
- 0.6647660145937014
- -1.1061015666115643
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.08
- 0.99
sim_perturbation: ''
