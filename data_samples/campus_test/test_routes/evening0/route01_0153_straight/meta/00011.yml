ublox_latitude: 34.6946579
ublox_longitude: 137.4205499
wit_EKF_rpy:
- 0.1470439694794559
- 0.34221177762296023
- -162.22958259203529
whill_local_position_xyz:
- 39.071815936482515
- 9.763856825109038
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5671862305681872
whill_steering: 0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.177777777777779
- 8.281481481481482
sim_time: 41.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002412043243488728
- -0.0033065710530885114
- 0.0514934141622609
wit_linear_acceleration_xyz:
- -0.025440597950070996
- 0.09179312689504664
- 9.840243074360352
wit_magnetic_field_xyz:
- -22.547551384724372
- -2.1854517084909073
- -31.62211956430299
sim_true_position_xy:
- 49.15890879257027
- -37.29625248080427
sim_true_heading: -2.8355042686490064
sim_true_latitude: 34.69466379966419
sim_true_longitude: 137.42053651716043
sim_true_wheel_angular_velo:
- 8.147834191039692
- 8.315069231002196
sim_gnss_error_en:
- 1.229985715468661
- -0.6512270178219577
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.99
sim_perturbation: ''
