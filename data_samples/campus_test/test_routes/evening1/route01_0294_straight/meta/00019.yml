ublox_latitude: 34.6942739
ublox_longitude: 137.4206759
wit_EKF_rpy:
- 0.0412020682358112
- 0.06311287535926409
- -161.69482391043263
whill_local_position_xyz:
- 39.83535605278239
- 54.36194308050567
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5814397718798605
whill_steering: 0.0
whill_throttle: 0.0
whill_LR_wheel_angular_velo:
- 0.5777777777777778
- 0.5555555555555556
sim_time: 78.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00017368140332931837
- 0.0018709739195380368
- 0.0021513927608747974
wit_linear_acceleration_xyz:
- -0.15527259950026057
- 0.007243601230522441
- 9.83012055369589
wit_magnetic_field_xyz:
- -22.331820480270128
- -2.0215187148995883
- -31.25606898289541
sim_true_position_xy:
- 62.20514775844532
- -79.72283911066933
sim_true_heading: -2.8183714285643444
sim_true_latitude: 34.694281353468064
sim_true_longitude: 137.4206788998482
sim_true_wheel_angular_velo:
- 0.5649259117192134
- 0.5741191378969117
sim_gnss_error_en:
- -0.2731293207362716
- -0.8258336122226492
sim_target_speed: 0.0
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.0
sim_perturbation: ''
