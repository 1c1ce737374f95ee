ublox_latitude: 34.6939686
ublox_longitude: 137.4206508
wit_EKF_rpy:
- -0.07613084189329343
- 0.06516925016051818
- 105.0739935387673
whill_local_position_xyz:
- 54.07627078606749
- 86.34963956865546
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.09091818772764323
whill_steering: -0.07
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.325925925925926
- 8.133333333333333
sim_time: 115.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0014347561476088068
- -0.0009679242385797968
- -0.07268205109939026
wit_linear_acceleration_xyz:
- -0.011144933780450022
- -0.10215994907390302
- 9.798437574944867
wit_magnetic_field_xyz:
- 4.785523664549745
- -35.40979339694223
- -31.114837163212087
sim_true_position_xy:
- 59.78793488292027
- -114.9076434147205
sim_true_heading: 1.8177675194650948
sim_true_latitude: 34.69396418762193
sim_true_longitude: 137.42065251617487
sim_true_wheel_angular_velo:
- 8.34444894939228
- 8.111222757704045
sim_gnss_error_en:
- -0.155465550161618
- 0.48595022154237966
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.07
- 0.98
sim_perturbation: ''
