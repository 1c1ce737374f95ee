ublox_latitude: 34.6948085
ublox_longitude: 137.4206548
wit_EKF_rpy:
- 0.01802013767145215
- -0.14749316170015542
- -73.12275642908106
whill_local_position_xyz:
- 23.51248513943961
- 88.8648622464783
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.06511478205681631
whill_steering: 0.0
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.362962962962964
- 8.170370370370371
sim_time: 96.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00038755674293355593
- -0.004410808602980372
- -0.03144931650903803
wit_linear_acceleration_xyz:
- -0.01921616841188617
- -0.03695410585106918
- 9.800254194747854
wit_magnetic_field_xyz:
- 15.577249637736406
- 23.111561436785884
- -31.367344515779788
sim_true_position_xy:
- 60.09275659007824
- -20.397535671437076
sim_true_heading: -1.2758332623084074
sim_true_latitude: 34.694816128980015
sim_true_longitude: 137.4206558496719
sim_true_wheel_angular_velo:
- 8.332815999667705
- 8.22914144204595
sim_gnss_error_en:
- -0.100158642989847
- -0.8450501161473334
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 1.0
sim_perturbation: ''
