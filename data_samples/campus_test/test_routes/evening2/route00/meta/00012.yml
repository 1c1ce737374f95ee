ublox_latitude: 34.6957987
ublox_longitude: 137.4186099
wit_EKF_rpy:
- 0.01722719624765517
- 0.32459671713863647
- 113.73098630556512
whill_local_position_xyz:
- 2.1510267845403837
- 0.008127773984836948
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.01164223820346365
whill_steering: 0.01
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 6.940740740740741
- 7.0962962962962965
sim_time: 3.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0005297431006136311
- -0.0015340206155608385
- 0.007576451260732345
wit_linear_acceleration_xyz:
- 0.033346650881266794
- 0.013027720240872493
- 9.80386265318314
wit_magnetic_field_xyz:
- -0.17428733416052994
- -35.854806932255876
- -31.79095077842417
sim_true_position_xy:
- -127.81657575779587
- 86.9332219100905
sim_true_heading: 1.9896256883160337
sim_true_latitude: 34.69578363302834
sim_true_longitude: 137.41860499934438
sim_true_wheel_angular_velo:
- 7.026007455811063
- 7.057295297850441
sim_gnss_error_en:
- 0.4503310025379671
- 1.6683385890234632
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
