ublox_latitude: 34.6957833
ublox_longitude: 137.4185839
wit_EKF_rpy:
- -0.2876224831336544
- 0.3544265864860323
- 116.88432785205848
whill_local_position_xyz:
- 3.7158375028690074
- 0.011704646032841479
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.05625360950832113
whill_steering: 0.23
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.859259259259259
- 7.325925925925926
sim_time: 4.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.000979645597307176
- 0.0035191869332067845
- 0.11217334972841454
wit_linear_acceleration_xyz:
- -0.027675625078987735
- 0.06968667390347434
- 9.862316578259433
wit_magnetic_field_xyz:
- -2.00895541043803
- -35.32806195007271
- -31.48741098972498
sim_true_position_xy:
- -129.23511190781903
- 86.3161362811272
sim_true_heading: 2.0344460224875878
sim_true_latitude: 34.69577807026354
sim_true_longitude: 137.41858951741813
sim_true_wheel_angular_velo:
- 6.889254427082064
- 7.2548338202065015
sim_gnss_error_en:
- -0.5123445899584357
- 0.5838600206631749
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
