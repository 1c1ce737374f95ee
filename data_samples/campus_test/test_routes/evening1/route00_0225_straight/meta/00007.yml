ublox_latitude: 34.6944835
ublox_longitude: 137.4205711
wit_EKF_rpy:
- 0.0003446133077571488
- -0.3211960756732626
- 19.575982312804772
whill_local_position_xyz:
- 7.4126281284507956
- 55.03495534407251
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6423749182389764
whill_steering: 0.03
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.133333333333333
- 8.207407407407407
sim_time: 58.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0037768858920460622
- 0.0029339095329430267
- 0.026048889863365197
wit_linear_acceleration_xyz:
- -0.0005003595932191237
- 0.029830201684172587
- 9.820784136283732
wit_magnetic_field_xyz:
- 40.526358021132566
- -11.583012089287928
- -32.72654312462188
sim_true_position_xy:
- 52.11784523147904
- -56.83034585309525
sim_true_heading: 0.3056451280591719
sim_true_latitude: 34.694487713570176
sim_true_longitude: 137.42056880959717
sim_true_wheel_angular_velo:
- 8.16983847041025
- 8.244945830828097
sim_gnss_error_en:
- 0.20548183454288907
- -0.46319427546596464
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.98
sim_perturbation: ''
