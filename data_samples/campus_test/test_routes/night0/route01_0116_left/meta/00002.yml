ublox_latitude: 34.6947622
ublox_longitude: 137.4205522
wit_EKF_rpy:
- 0.14210125763674958
- -0.4682170525091084
- 109.23709549487504
whill_local_position_xyz:
- 34.87278681584162
- -0.06411470639699238
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.004810377435066638
whill_steering: 0.04
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.666666666666667
- 6.851851851851852
sim_time: 29.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00021360959558276477
- -0.0005703571953797077
- 0.03347455310572817
wit_linear_acceleration_xyz:
- 0.013710440325990933
- 0.05695959543614808
- 9.835507480415105
wit_magnetic_field_xyz:
- 2.2695227162509917
- -36.27468980297191
- -31.541326763843912
sim_true_position_xy:
- 50.369228336347376
- -26.693681584564416
sim_true_heading: 1.8794890952127865
sim_true_latitude: 34.694759374233016
sim_true_longitude: 137.42054972714186
sim_true_wheel_angular_velo:
- 6.67265938175726
- 6.7769181194146775
sim_gnss_error_en:
- 0.23037297033741455
- 0.31576026615635333
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.81
sim_perturbation: ''
