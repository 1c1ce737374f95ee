ublox_latitude: 34.6948573
ublox_longitude: 137.4207954
wit_EKF_rpy:
- 0.06654038925697493
- 0.0004169239164665729
- -71.27999515602944
whill_local_position_xyz:
- 36.96907849417209
- 89.2518116986068
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.08716868662304839
whill_steering: -0.02
whill_throttle: 0.94
whill_LR_wheel_angular_velo:
- 4.059259259259259
- 4.0814814814814815
sim_time: 108.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0007046834152180224
- -0.0018496363741702696
- -0.008219635247550656
wit_linear_acceleration_xyz:
- 0.666595392617604
- 0.008247357868525186
- 9.794831346491383
wit_magnetic_field_xyz:
- 16.540409917764197
- 22.431443187604927
- -30.285012851444012
sim_true_position_xy:
- 72.84378791775931
- -16.324005174510948
sim_true_heading: -1.244420230570142
sim_true_latitude: 34.69485284812802
sim_true_longitude: 137.42079501421165
sim_true_wheel_angular_velo:
- 4.095986255831786
- 4.078108862272622
sim_gnss_error_en:
- 0.034378649323208256
- 0.49713368835017213
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.94
sim_perturbation: ''
