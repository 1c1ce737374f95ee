ublox_latitude: 34.694097
ublox_longitude: 137.4207241
wit_EKF_rpy:
- 0.08389793961212287
- -0.03544018237128672
- 18.193347376060355
whill_local_position_xyz:
- 10.271647316145813
- 9.953036538252038
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6443231799766374
whill_steering: 0.02
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.081481481481482
- 8.222222222222223
sim_time: 19.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00018556241206566675
- -0.001532626619164609
- 0.03609486520357655
wit_linear_acceleration_xyz:
- 0.017176619650564176
- 0.05815860338670073
- 9.806033709733246
wit_magnetic_field_xyz:
- 41.23325578056434
- -11.338602570643564
- -31.79521258901713
sim_true_position_xy:
- 65.39168311343455
- -100.17685693179872
sim_true_heading: 0.3044827934492238
sim_true_latitude: 34.694096974845955
sim_true_longitude: 137.42071367574692
sim_true_wheel_angular_velo:
- 8.110360867441218
- 8.218334012445494
sim_gnss_error_en:
- 0.9561703273534164
- 0.0029837288801133344
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.98
sim_perturbation: ''
