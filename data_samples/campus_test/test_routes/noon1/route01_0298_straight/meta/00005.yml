ublox_latitude: 34.6943079
ublox_longitude: 137.4206616
wit_EKF_rpy:
- -0.33655448927990744
- 0.34467510739890217
- -162.63065874165335
whill_local_position_xyz:
- 39.38193628714075
- 50.29350511546119
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.577431899584298
whill_steering: -0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.170370370370371
- 8.303703703703704
sim_time: 75.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00280712438593165
- 0.0024278739867469455
- 0.0070590322368702515
wit_linear_acceleration_xyz:
- 0.04106926425688729
- -0.052025382440089155
- 9.795843648432587
wit_magnetic_field_xyz:
- -22.98166914898717
- -2.601957414045854
- -30.810292211536307
sim_true_position_xy:
- 61.028128882178216
- -75.88992947158997
sim_true_heading: -2.83361235573458
sim_true_latitude: 34.69431590449268
sim_true_longitude: 137.420666054276
sim_true_wheel_angular_velo:
- 8.194271305027629
- 8.204749476113147
sim_gnss_error_en:
- -0.411255395051
- -0.8827797834167672
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.99
sim_perturbation: ''
