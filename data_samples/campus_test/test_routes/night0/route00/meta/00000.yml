ublox_latitude: 34.6957916
ublox_longitude: 137.4186239
wit_EKF_rpy:
- -0.2866750430391014
- 0.04641427456963703
- 113.67095815997638
whill_local_position_xyz:
- 0.0
- 0.0
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0
whill_steering: 0.0
whill_throttle: 0.2
whill_LR_wheel_angular_velo:
- -0.0
- -0.014814814814814815
sim_time: 0.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0005399021957212418
- 0.0031637381417803576
- 0.0005373838488065039
wit_linear_acceleration_xyz:
- -0.007987875003978039
- -0.04933642454769645
- 9.860451346467892
wit_magnetic_field_xyz:
- -0.4819589118171446
- -35.64612393385177
- -31.021403001530032
sim_true_position_xy:
- -125.8593226965671
- 87.7860595511074
sim_true_heading: 1.977992158698418
sim_true_latitude: 34.69579132099374
sim_true_longitude: 137.4186263608388
sim_true_wheel_angular_velo:
- 0.0
- 0.0
sim_gnss_error_en:
- -0.22439565680768553
- 0.030824394524601464
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
