ublox_latitude: 34.6946723
ublox_longitude: 137.420538
wit_EKF_rpy:
- 0.05471822865332728
- 0.2689953676733554
- -159.6447090900561
whill_local_position_xyz:
- 39.302011812650825
- 9.641451688450134
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5986131664466907
whill_steering: -0.02
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.088888888888889
- 8.362962962962964
sim_time: 41.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.000276056237846553
- -0.0019249844438003253
- 0.05414856435590221
wit_linear_acceleration_xyz:
- -0.04620053350898001
- 0.07384732405477769
- 9.840596692261839
wit_magnetic_field_xyz:
- -23.02647682992206
- -1.66714787285466
- -30.517827233731953
sim_true_position_xy:
- 49.15504282097793
- -37.22645897146744
sim_true_heading: -2.7998378442435
sim_true_latitude: 34.69466442880318
sim_true_longitude: 137.42053647497153
sim_true_wheel_angular_velo:
- 8.105202301880558
- 8.268883078347057
sim_gnss_error_en:
- 0.13827867460913157
- 0.8736930239346068
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.98
sim_perturbation: ''
