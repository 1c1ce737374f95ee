ublox_latitude: 34.6948306
ublox_longitude: 137.4206699
wit_EKF_rpy:
- 0.036228655643034034
- 0.09969638157067945
- -72.96705122003326
whill_local_position_xyz:
- 25.8610433186593
- 88.46738207963757
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.05811841858931612
whill_steering: 0.01
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.222222222222223
- 8.296296296296296
sim_time: 96.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0014152434426533856
- 0.0005291057605236653
- -0.015008865653762594
wit_linear_acceleration_xyz:
- 0.016259479873284896
- -0.008555848640246435
- 9.81237779163255
wit_magnetic_field_xyz:
- 15.462418739442366
- 22.146098812935474
- -30.715514017442807
sim_true_position_xy:
- 62.17358245163619
- -19.738073714902384
sim_true_heading: -1.2735828409195304
sim_true_latitude: 34.69482207343559
sim_true_longitude: 137.4206785597613
sim_true_wheel_angular_velo:
- 8.31167019718669
- 8.275993392157641
sim_gnss_error_en:
- -0.7916631151169904
- 0.9471581447409428
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 1.0
sim_perturbation: ''
