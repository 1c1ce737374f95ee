ublox_latitude: 34.6943007
ublox_longitude: 137.4206568
wit_EKF_rpy:
- -0.10076823351702571
- 0.048144916620704956
- -163.66578390703506
whill_local_position_xyz:
- 39.474190181307314
- 50.18798875134276
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5672614753759224
whill_steering: -0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.251851851851852
- 8.222222222222223
sim_time: 74.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.004263102924157318
- 0.00019216804620033863
- -0.0016399684460015114
wit_linear_acceleration_xyz:
- -0.008261702265203901
- -0.017934036904501786
- 9.831979388795844
wit_magnetic_field_xyz:
- -22.692776591418838
- -2.6300835314081965
- -30.444130771683326
sim_true_position_xy:
- 61.10754930102819
- -76.10191982727608
sim_true_heading: -2.8389917559786455
sim_true_latitude: 34.694313993545705
sim_true_longitude: 137.4206669210464
sim_true_wheel_angular_velo:
- 8.253068200303792
- 8.252236506024467
sim_gnss_error_en:
- -0.9308342251463393
- -1.4694753765794772
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.99
sim_perturbation: ''
