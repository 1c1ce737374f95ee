ublox_latitude: 34.6947531
ublox_longitude: 137.4205334
wit_EKF_rpy:
- 0.03185581094119755
- 0.03183887220955309
- 124.58098606648832
whill_local_position_xyz:
- 36.954620193585136
- 0.2705948936523122
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.2922835165829289
whill_steering: 0.41
whill_throttle: 0.79
whill_LR_wheel_angular_velo:
- 6.155555555555556
- 7.074074074074074
sim_time: 31.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0017150605987692443
- -0.0033747107083142098
- 0.3003135965894987
wit_linear_acceleration_xyz:
- -0.01657695416820163
- 0.3057069788056936
- 9.83607886460337
wit_magnetic_field_xyz:
- -6.304582645484557
- -33.470938085639624
- -32.38071030038181
sim_true_position_xy:
- 48.282617225886106
- -27.615016221751407
sim_true_heading: 2.172667140046891
sim_true_latitude: 34.69475106915789
sim_true_longitude: 137.4205269539239
sim_true_wheel_angular_velo:
- 6.1218944185938415
- 7.102536917136046
sim_gnss_error_en:
- 0.5864815525695323
- 0.22839181678711692
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.41
- 0.79
sim_perturbation: ''
