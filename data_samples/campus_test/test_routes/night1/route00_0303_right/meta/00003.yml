ublox_latitude: 34.6946997
ublox_longitude: 137.4204849
wit_EKF_rpy:
- -0.1272886407858959
- 0.014938938005115126
- 14.76424306243773
whill_local_position_xyz:
- 6.214951703970659
- 81.01225610016495
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.598395424998617
whill_steering: -0.08
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.207407407407407
- 8.177777777777779
sim_time: 76.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0014789187844209458
- 0.002294131940040453
- -0.01538928249295768
wit_linear_acceleration_xyz:
- -0.013679689076674328
- -0.039763338533786774
- 9.851323448436775
wit_magnetic_field_xyz:
- 40.92247234688843
- -9.572992423516867
- -32.86635319286512
sim_true_position_xy:
- 44.521315055157736
- -32.239600656456176
sim_true_heading: 0.2718515851704013
sim_true_latitude: 34.694709381992595
sim_true_longitude: 137.42048590302784
sim_true_wheel_angular_velo:
- 8.207185849235929
- 8.155858771727269
sim_gnss_error_en:
- -0.08813339391828122
- -1.069708965899355
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.08
- 0.99
sim_perturbation: ''
