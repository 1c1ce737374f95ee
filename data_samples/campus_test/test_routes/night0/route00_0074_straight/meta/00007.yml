ublox_latitude: 34.6941069
ublox_longitude: 137.4207073
wit_EKF_rpy:
- -0.167034313218851
- 0.15765526416548975
- 20.604349940187625
whill_local_position_xyz:
- 10.188673219236518
- 11.404268604217922
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6808764089239971
whill_steering: -0.06
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.28888888888889
- 8.303703703703704
sim_time: 20.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0005564268432746932
- 0.004272845844289212
- -0.022470742187808507
wit_linear_acceleration_xyz:
- 0.00617245221772449
- -0.055346711154578856
- 9.87086174045032
wit_magnetic_field_xyz:
- 40.50414686691307
- -11.898535857570952
- -31.25343902222517
sim_true_position_xy:
- 64.94133686837733
- -98.82909834564494
sim_true_heading: 0.34194360819502423
sim_true_latitude: 34.69410912395991
sim_true_longitude: 137.42070876083415
sim_true_wheel_angular_velo:
- 8.309883629077897
- 8.23139909543789
sim_gnss_error_en:
- -0.13227178774109485
- -0.24723682982629083
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.06
- 1.0
sim_perturbation: ''
