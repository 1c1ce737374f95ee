ublox_latitude: 34.6940731
ublox_longitude: 137.4207282
wit_EKF_rpy:
- 0.07482541851121494
- 0.3035931691174386
- 17.778961989619923
whill_local_position_xyz:
- 10.452016910474951
- 8.351360163516189
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6029734823179882
whill_steering: 0.07
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.170370370370371
- 8.414814814814815
sim_time: 17.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002229576816981189
- -0.001736606472038571
- 0.06789816409006091
wit_linear_acceleration_xyz:
- 0.02585654713627409
- 0.09667529228844995
- 9.79876132806835
wit_magnetic_field_xyz:
- 41.29590336064857
- -11.018924926534725
- -31.97905991611854
sim_true_position_xy:
- 65.91221319967262
- -101.71360806505213
sim_true_heading: 0.2654795566164152
sim_true_latitude: 34.69408312209383
sim_true_longitude: 137.4207193566201
sim_true_wheel_angular_velo:
- 8.176387042024299
- 8.385710783470245
sim_gnss_error_en:
- 0.8097943930779353
- -1.1090217172934866
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.07
- 0.99
sim_perturbation: ''
