ublox_latitude: 34.6946686
ublox_longitude: 137.4205358
wit_EKF_rpy:
- 0.16988196957105545
- -0.14675005388423287
- -163.09096096230937
whill_local_position_xyz:
- 38.957730520836115
- 8.299111011152508
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5181413195116713
whill_steering: 0.08
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.170370370370371
- 8.303703703703704
sim_time: 42.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0038097211846878543
- -0.0030706500032859057
- 0.0590019111101032
wit_linear_acceleration_xyz:
- -0.019380786697816805
- 0.10047526418732405
- 9.785566121233511
wit_magnetic_field_xyz:
- -23.219819626741206
- -2.883992926336859
- -31.52323701518443
sim_true_position_xy:
- 48.83141165400032
- -36.1477749131001
sim_true_heading: -2.872631053033723
sim_true_latitude: 34.69467415238752
sim_true_longitude: 137.4205329429442
sim_true_wheel_angular_velo:
- 8.184422149729585
- 8.376333373077085
sim_gnss_error_en:
- 0.264305685171564
- -0.6164249658731027
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.08
- 1.0
sim_perturbation: ''
