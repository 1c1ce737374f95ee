ublox_latitude: 34.6948278
ublox_longitude: 137.4206818
wit_EKF_rpy:
- 0.14700848414877335
- 0.2565070257344355
- -73.03148937311201
whill_local_position_xyz:
- 24.00991648808876
- 89.37914056211618
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.11110252646550844
whill_steering: -0.01
whill_throttle: 0.96
whill_LR_wheel_angular_velo:
- 8.044444444444444
- 8.022222222222222
sim_time: 95.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.003151072455434373
- -0.004335975159444614
- -0.006739593888232007
wit_linear_acceleration_xyz:
- -0.04383168772756838
- 0.018438540359119942
- 9.790553159290548
wit_magnetic_field_xyz:
- 14.810273858342976
- 21.66326821102935
- -31.943243125943738
sim_true_position_xy:
- 61.2229446545234
- -20.043369598417684
sim_true_heading: -1.2547082217645773
sim_true_latitude: 34.69481932146794
sim_true_longitude: 137.4206681845198
sim_true_wheel_angular_velo:
- 8.03372260805435
- 8.017381167532204
sim_gnss_error_en:
- 1.2429594188791773
- 0.93861334015645
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.96
sim_perturbation: ''
