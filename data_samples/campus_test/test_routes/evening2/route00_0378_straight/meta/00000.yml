ublox_latitude: 34.6948233
ublox_longitude: 137.420643
wit_EKF_rpy:
- 0.037887284033783136
- 0.095185981536224
- -70.64689019005716
whill_local_position_xyz:
- 23.08795547690074
- 88.24156229136824
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.09962077672057827
whill_steering: -0.02
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.11111111111111
- 8.237037037037037
sim_time: 94.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0003377228259036193
- -0.0005120896577783091
- 0.0017645911503332843
wit_linear_acceleration_xyz:
- 0.005835769454774094
- 0.012423774742017078
- 9.863569199975926
wit_magnetic_field_xyz:
- 16.999666679596032
- 23.18966422126143
- -30.395533542251595
sim_true_position_xy:
- 59.52121855323571
- -20.618335273839648
sim_true_heading: -1.2321632631230528
sim_true_latitude: 34.694814138662245
sim_true_longitude: 137.42064961191562
sim_true_wheel_angular_velo:
- 8.197462102049926
- 8.207547548772986
sim_gnss_error_en:
- -0.6013134512535757
- 1.0179916429573568
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 1.0
sim_perturbation: ''
