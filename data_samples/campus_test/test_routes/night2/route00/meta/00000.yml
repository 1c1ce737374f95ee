ublox_latitude: 34.6957848
ublox_longitude: 137.4186217
wit_EKF_rpy:
- 0.12465351115245578
- 0.280483606540379
- 113.54770248940237
whill_local_position_xyz:
- 0.0
- 0.0
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0
whill_steering: 0.01
whill_throttle: 0.2
whill_LR_wheel_angular_velo:
- 0.0
- -0.0
sim_time: 0.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0009711917290212606
- -0.0036341521990334636
- 0.0008042449169939586
wit_linear_acceleration_xyz:
- -0.048060448895388255
- 0.021359006302096823
- 9.817444960427778
wit_magnetic_field_xyz:
- 0.24965466366639485
- -35.59131301806309
- -32.35990422600992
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
- -0.42649282491828505
- -0.7239785731155303
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
