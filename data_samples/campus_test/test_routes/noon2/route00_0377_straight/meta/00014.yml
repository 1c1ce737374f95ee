ublox_latitude: 34.6948327
ublox_longitude: 137.4207055
wit_EKF_rpy:
- 0.084097151560577
- 0.07418358626648003
- -73.96704085190619
whill_local_position_xyz:
- 26.417549932178805
- 89.63059281448055
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.09796796044168452
whill_steering: 0.0
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.155555555555555
- 8.133333333333333
sim_time: 97.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0014840176260573785
- -0.0014984961233119646
- -0.005061576932076779
wit_linear_acceleration_xyz:
- -0.03488144332996219
- 0.009605216386762379
- 9.77734821542464
wit_magnetic_field_xyz:
- 14.824806719292855
- 22.437545341286917
- -31.88127515924786
sim_true_position_xy:
- 63.52680117722336
- -19.308951906285138
sim_true_heading: -1.2686579512088125
sim_true_latitude: 34.69482594157996
sim_true_longitude: 137.42069332876355
sim_true_wheel_angular_velo:
- 8.141167163327918
- 8.132557613175031
sim_gnss_error_en:
- 1.117442444583493
- 0.7528314793519902
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.98
sim_perturbation: ''
