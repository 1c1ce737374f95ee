ublox_latitude: 34.695765
ublox_longitude: 137.4185715
wit_EKF_rpy:
- 0.2343482521072849
- 0.2340235296678678
- 131.84150479589658
whill_local_position_xyz:
- 5.058966299817785
- 0.2578266864891028
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.32014611779446545
whill_steering: 0.42
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 6.740740740740741
- 7.65925925925926
sim_time: 5.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.001059795348393772
- -0.0029772918683465227
- 0.313537585956089
wit_linear_acceleration_xyz:
- -0.028998908804977283
- 0.3773784145959421
- 9.819964931431624
wit_magnetic_field_xyz:
- -9.608610536028358
- -31.736545512195303
- -32.15010420700132
sim_true_position_xy:
- -130.37808008610097
- 85.55652953621122
sim_true_heading: 2.2984025563371304
sim_true_latitude: 34.695771222805746
sim_true_longitude: 137.41857704308717
sim_true_wheel_angular_velo:
- 6.698896136676214
- 7.71004068260307
sim_gnss_error_en:
- -0.5079194009566507
- -0.6892432396423204
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
