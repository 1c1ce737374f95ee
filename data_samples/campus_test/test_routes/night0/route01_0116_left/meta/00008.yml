ublox_latitude: 34.6947631
ublox_longitude: 137.4205359
wit_EKF_rpy:
- 0.16958433007786097
- 0.08426761275506385
- 116.38842358538321
whill_local_position_xyz:
- 36.391217408164756
- -0.004878102549086862
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.11974964514367459
whill_steering: 0.27
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.407407407407407
- 7.066666666666667
sim_time: 31.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0022155731318389675
- -0.00022584768303266758
- 0.1702367457221362
wit_linear_acceleration_xyz:
- -0.025554789363859076
- 0.19973462733944233
- 9.820588905659472
wit_magnetic_field_xyz:
- -1.558499622285246
- -35.242424179386816
- -31.43582047820745
sim_true_position_xy:
- 48.95099978003694
- -27.215200391381543
sim_true_heading: 2.00393878462706
sim_true_latitude: 34.694754673181166
sim_true_longitude: 137.42053424863883
sim_true_wheel_angular_velo:
- 6.421853427328696
- 6.969047154776663
sim_gnss_error_en:
- 0.1469807076384118
- 0.9384312834186861
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.27
- 0.81
sim_perturbation: ''
