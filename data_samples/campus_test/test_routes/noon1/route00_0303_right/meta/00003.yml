ublox_latitude: 34.6947068
ublox_longitude: 137.4205064
wit_EKF_rpy:
- 0.21921349887517216
- -0.3889453068392961
- 17.47866931935546
whill_local_position_xyz:
- 6.941815414811071
- 80.3798964964777
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6252144315048704
whill_steering: -0.08
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.318518518518518
- 8.244444444444445
sim_time: 76.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0011510390382609482
- -0.0010664258553593352
- -0.021585693208388063
wit_linear_acceleration_xyz:
- 0.011202332086376028
- 0.00909693680920716
- 9.833923677908388
wit_magnetic_field_xyz:
- 40.66131781753167
- -10.309692386869246
- -32.33743285068784
sim_true_position_xy:
- 44.59114914755707
- -32.5176721961446
sim_true_heading: 0.3146657829399975
sim_true_latitude: 34.6947068753726
sim_true_longitude: 137.42048666517837
sim_true_wheel_angular_velo:
- 8.357703140818035
- 8.278033675204867
sim_gnss_error_en:
- 1.8047183864926835
- -0.011086116301787685
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.08
- 0.99
sim_perturbation: ''
