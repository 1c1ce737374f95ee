ublox_latitude: 34.6941654
ublox_longitude: 137.420691
wit_EKF_rpy:
- 0.11795011352590806
- 0.2971616940429802
- 18.487214873359523
whill_local_position_xyz:
- 9.704340694591366
- 18.26656038235573
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6437318851426086
whill_steering: 0.0
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.237037037037037
- 8.222222222222223
sim_time: 26.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0013651849036670433
- 0.0013345400318765942
- -0.006297731481534452
wit_linear_acceleration_xyz:
- 0.0047220513163110395
- 0.011860543618815965
- 9.801104996066705
wit_magnetic_field_xyz:
- 41.3900096667508
- -11.133111508295872
- -31.60889054386915
sim_true_position_xy:
- 62.93615597802003
- -92.2008824162248
sim_true_heading: 0.30285430336725394
sim_true_latitude: 34.694168872738224
sim_true_longitude: 137.42068687705887
sim_true_wheel_angular_velo:
- 8.24928162806291
- 8.219273386837708
sim_gnss_error_en:
- 0.3810581929374215
- -0.38830472309497766
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.99
sim_perturbation: ''
