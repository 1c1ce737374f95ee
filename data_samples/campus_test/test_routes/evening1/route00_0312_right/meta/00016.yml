ublox_latitude: 34.6947332
ublox_longitude: 137.4204878
wit_EKF_rpy:
- -0.15380427358569826
- 0.15580359608368327
- -15.606566128043616
whill_local_position_xyz:
- 6.34328163758641
- 84.45731069043522
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.0376028814665832
whill_steering: -0.23
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.54814814814815
- 7.7481481481481485
sim_time: 82.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00401438947637466
- 0.002463175055549146
- -0.24961960742854453
wit_linear_acceleration_xyz:
- -0.004428362690937454
- -0.33406949924320306
- 9.800523287829277
wit_magnetic_field_xyz:
- 38.576650409005545
- 5.886308901940779
- -32.672905474217345
sim_true_position_xy:
- 44.27301655444587
- -28.361221143176063
sim_true_heading: -0.30180406545859517
sim_true_latitude: 34.69474434283322
sim_true_longitude: 137.4204831933157
sim_true_wheel_angular_velo:
- 8.574187676414006
- 7.769024068926579
sim_gnss_error_en:
- 0.42576282558269557
- -1.2346887872648782
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.23
- 0.98
sim_perturbation: ''
