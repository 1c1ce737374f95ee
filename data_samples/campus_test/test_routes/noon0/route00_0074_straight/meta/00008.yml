ublox_latitude: 34.6941051
ublox_longitude: 137.4207147
wit_EKF_rpy:
- -0.006421024489501034
- -0.16623317906248622
- 19.556099614968364
whill_local_position_xyz:
- 10.136249277606016
- 11.480512115933259
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6664727538634307
whill_steering: -0.03
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.185185185185185
- 8.177777777777779
sim_time: 20.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002032640783387337
- 0.0008683015580274442
- -2.4813958567627327e-05
wit_linear_acceleration_xyz:
- -0.004879826632715174
- -0.00145689784611089
- 9.807075043133038
wit_magnetic_field_xyz:
- 40.82158167704019
- -11.779084453077603
- -31.73592612195006
sim_true_position_xy:
- 64.90974442180708
- -98.71901215179756
sim_true_heading: 0.32628582528685524
sim_true_latitude: 34.694110116310675
sim_true_longitude: 137.42070841604698
sim_true_wheel_angular_velo:
- 8.191009618914393
- 8.182699927451305
sim_gnss_error_en:
- 0.5794401653297683
- -0.5561571759145605
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 0.98
sim_perturbation: ''
