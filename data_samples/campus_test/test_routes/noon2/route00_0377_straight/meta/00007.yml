ublox_latitude: 34.6948276
ublox_longitude: 137.4206845
wit_EKF_rpy:
- 0.17677023583709164
- 0.3568201337060021
- -73.12536868250567
whill_local_position_xyz:
- 24.309000627171745
- 89.41229932934095
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.10971058473020194
whill_steering: -0.01
whill_throttle: 0.96
whill_LR_wheel_angular_velo:
- 8.02962962962963
- 8.0
sim_time: 96.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0013491472983731322
- -0.0024208343273421527
- -0.008273653236827843
wit_linear_acceleration_xyz:
- -0.049846619999965085
- 0.0216857754857653
- 9.78800974619745
wit_magnetic_field_xyz:
- 15.099842570032925
- 22.978462544410274
- -31.643736259169096
sim_true_position_xy:
- 61.50889382854282
- -19.950075186151388
sim_true_heading: -1.2562077591033938
sim_true_latitude: 34.69482016243348
sim_true_longitude: 137.42067130536327
sim_true_wheel_angular_velo:
- 8.027683463302544
- 8.006006221920757
sim_gnss_error_en:
- 1.207005282297532
- 0.8205380058738759
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.96
sim_perturbation: ''
