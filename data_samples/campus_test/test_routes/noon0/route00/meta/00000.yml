ublox_latitude: 34.695785
ublox_longitude: 137.4186353
wit_EKF_rpy:
- 0.03183626532155869
- -0.14330251964493404
- 113.87551059696868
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
- -0.007407407407407408
- 0.0
sim_time: 0.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0030753259253748686
- -0.00035255379347496176
- 0.00146422287111439
wit_linear_acceleration_xyz:
- 0.02454990119266712
- 0.00545402481397967
- 9.815616495347584
wit_magnetic_field_xyz:
- -0.5184898429998843
- -36.00760966159546
- -31.818257232674927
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
- 0.821562771817796
- -0.6979787556889798
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
