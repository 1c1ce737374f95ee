ublox_latitude: 34.6957833
ublox_longitude: 137.4186254
wit_EKF_rpy:
- -0.021365692274392875
- 0.029493012290111902
- 114.21586310774073
whill_local_position_xyz:
- 0.6553013845661708
- 0.002086550233237457
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.004903561568145924
whill_steering: -0.01
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 5.740740740740741
- 5.733333333333333
sim_time: 1.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0013483820010943197
- 0.0031638437538542984
- 0.0007494117777035771
wit_linear_acceleration_xyz:
- 0.3505013914573326
- -0.0036167119044932944
- 9.818672410795381
wit_magnetic_field_xyz:
- -0.5368497479828096
- -36.55905961002083
- -32.46395281436366
sim_true_position_xy:
- -126.44238780613112
- 87.53227198997429
sim_true_heading: 1.983176212494838
sim_true_latitude: 34.69578903320809
sim_true_longitude: 137.41861999725546
sim_true_wheel_angular_velo:
- 5.747388238495097
- 5.746406618247526
sim_gnss_error_en:
- 0.498456460199368
- -0.637991054877846
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
