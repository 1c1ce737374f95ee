ublox_latitude: 34.6942912
ublox_longitude: 137.4206711
wit_EKF_rpy:
- -0.11981341399175088
- -0.2885352359950368
- -163.67100548864306
whill_local_position_xyz:
- 39.381499656768185
- 52.155084493351524
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5592802059134134
whill_steering: -0.01
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.214814814814815
- 8.274074074074074
sim_time: 77.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002976309220088784
- 0.0013982947551738987
- -0.014360415920432724
wit_linear_acceleration_xyz:
- -0.006195605578101998
- -0.041441263567581925
- 9.801529821048687
wit_magnetic_field_xyz:
- -22.729258803332876
- -3.2750624054719992
- -30.98765661001398
sim_true_position_xy:
- 61.57931921728879
- -77.6627320018706
sim_true_heading: -2.851949983262035
sim_true_latitude: 34.694299923906016
sim_true_longitude: 137.42067206977742
sim_true_wheel_angular_velo:
- 8.256818714498182
- 8.205097565730137
sim_gnss_error_en:
- -0.08735985569278845
- -0.9672777886361088
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.98
sim_perturbation: ''
