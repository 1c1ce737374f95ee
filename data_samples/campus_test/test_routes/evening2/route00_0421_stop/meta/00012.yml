ublox_latitude: 34.6948543
ublox_longitude: 137.420799
wit_EKF_rpy:
- 0.03330009417821973
- -0.2148481723403049
- -71.22970526927489
whill_local_position_xyz:
- 36.83512366343267
- 89.2400269672712
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0883488738457828
whill_steering: -0.01
whill_throttle: 0.8
whill_LR_wheel_angular_velo:
- 2.7333333333333334
- 2.7481481481481485
sim_time: 108.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0013077736454893977
- -0.0008253256807645171
- -0.005287896182103747
wit_linear_acceleration_xyz:
- 0.6256878865828012
- 0.004800395202516001
- 9.813520854545347
wit_magnetic_field_xyz:
- 15.825977037284964
- 22.07973943850843
- -30.941941797013097
sim_true_position_xy:
- 72.72068004632234
- -16.365753993148623
sim_true_heading: -1.2432889674500018
sim_true_latitude: 34.69485247180091
sim_true_longitude: 137.4207936706136
sim_true_wheel_angular_velo:
- 2.7589394381910886
- 2.748361974657844
sim_gnss_error_en:
- 0.48392673863038943
- 0.2075021309922337
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.8
sim_perturbation: ''
