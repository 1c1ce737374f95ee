ublox_latitude: 34.6947372
ublox_longitude: 137.4204812
wit_EKF_rpy:
- -0.046417819012417254
- 0.23364043177004518
- -18.823562969477532
whill_local_position_xyz:
- 6.953058284742817
- 84.90043772019601
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.011264468425584
whill_steering: -0.21
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.62962962962963
- 7.82962962962963
sim_time: 79.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002541570393450463
- 0.002499730472820335
- -0.25847957604889965
wit_linear_acceleration_xyz:
- -0.0068154492593427395
- -0.325998899726634
- 9.845651595452887
wit_magnetic_field_xyz:
- 38.78902173012643
- 7.626135472072363
- -32.02955729586573
sim_true_position_xy:
- 44.29570437240041
- -28.293614245882765
sim_true_heading: -0.3143081320898684
sim_true_latitude: 34.69474495226028
sim_true_longitude: 137.42048344093286
sim_true_wheel_angular_velo:
- 8.62861512514134
- 7.810139873020782
sim_gnss_error_en:
- -0.20604654939926076
- -0.8627452685665683
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.21
- 0.99
sim_perturbation: ''
