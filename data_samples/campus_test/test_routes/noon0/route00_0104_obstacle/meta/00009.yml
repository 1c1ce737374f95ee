ublox_latitude: 34.6941951
ublox_longitude: 137.4206847
wit_EKF_rpy:
- 0.10596332393511065
- -0.20772227534439533
- 19.248257897019244
whill_local_position_xyz:
- 9.496967511320678
- 21.011087792579946
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6578650661180465
whill_steering: -0.01
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.103703703703705
- 8.11111111111111
sim_time: 28.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0007332262874289405
- 0.00023840798678771789
- 0.011148372546297204
wit_linear_acceleration_xyz:
- 0.01339165777951801
- 0.030989960511999152
- 9.823272844040742
wit_magnetic_field_xyz:
- 40.59345482597792
- -11.20506784929309
- -31.158525855536688
sim_true_position_xy:
- 62.10791665193109
- -89.57154768210992
sim_true_heading: 0.3167581795547907
sim_true_latitude: 34.69419257437147
sim_true_longitude: 137.42067783795528
sim_true_wheel_angular_velo:
- 8.110123685744608
- 8.139294771519202
sim_gnss_error_en:
- 0.6291824440995388
- 0.2829290528902412
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.98
sim_perturbation: ''
