ublox_latitude: 34.6947452
ublox_longitude: 137.4205343
wit_EKF_rpy:
- 0.10507330573592656
- -0.20106192641847642
- 113.49341065764757
whill_local_position_xyz:
- 35.80142535732153
- -0.09607870459065032
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0644944653412767
whill_steering: 0.28
whill_throttle: 0.8
whill_LR_wheel_angular_velo:
- 6.392592592592593
- 6.82962962962963
sim_time: 32.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.005044106174913937
- -0.0024146481688904985
- 0.14681715667195097
wit_linear_acceleration_xyz:
- -0.01023588049270652
- 0.16230228169681732
- 9.748215543624266
wit_magnetic_field_xyz:
- -0.6102097779734785
- -35.08235051124764
- -32.280694380405045
sim_true_position_xy:
- 49.185707864750235
- -27.155782221618143
sim_true_heading: 1.955009622460798
sim_true_latitude: 34.6947552087824
sim_true_longitude: 137.420536810234
sim_true_wheel_angular_velo:
- 6.404695112345303
- 6.879511038013229
sim_gnss_error_en:
- -0.2264509424475231
- -1.1099382950080505
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.28
- 0.8
sim_perturbation: ''
