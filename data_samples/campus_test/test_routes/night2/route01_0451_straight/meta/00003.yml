ublox_latitude: 34.6939736
ublox_longitude: 137.4206763
wit_EKF_rpy:
- -0.05844541123737028
- 0.255047117838876
- 108.17153020666973
whill_local_position_xyz:
- 51.914783404124755
- 86.4561735531209
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.03775063917039569
whill_steering: -0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.155555555555555
- 8.296296296296296
sim_time: 113.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0023001840891918915
- -0.0016545757739309605
- 0.028003102932051965
wit_linear_acceleration_xyz:
- 0.0009088520656716035
- 0.025205966764942744
- 9.780106317870914
wit_magnetic_field_xyz:
- 3.316336806147681
- -35.74661268980353
- -30.984768089712826
sim_true_position_xy:
- 61.86285772748989
- -114.29269511554212
sim_true_heading: 1.8700692262901972
sim_true_latitude: 34.693969730820335
sim_true_longitude: 137.42067516160347
sim_true_wheel_angular_velo:
- 8.170912146160337
- 8.258743518071539
sim_gnss_error_en:
- 0.10845441738200277
- 0.4267957710896532
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.99
sim_perturbation: ''
