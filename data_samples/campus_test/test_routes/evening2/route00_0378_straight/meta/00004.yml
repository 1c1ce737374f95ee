ublox_latitude: 34.6948282
ublox_longitude: 137.4206554
wit_EKF_rpy:
- 0.013918710109336806
- 0.03472993953869348
- -71.41042355732989
whill_local_position_xyz:
- 24.317455439090242
- 88.35933723598657
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.08583215880715155
whill_steering: -0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.266666666666667
- 8.281481481481482
sim_time: 95.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0003921850694114172
- -0.002341772840164937
- -0.03228439627581588
wit_linear_acceleration_xyz:
- 0.005173608980375955
- -0.03387747972072885
- 9.79540320994296
wit_magnetic_field_xyz:
- 16.77438674864942
- 22.698761011959956
- -30.706284431379355
sim_true_position_xy:
- 60.69287115143928
- -20.211004527086878
sim_true_heading: -1.2457225349093024
sim_true_latitude: 34.69481781039002
sim_true_longitude: 137.42066239930887
sim_true_wheel_angular_velo:
- 8.35408890523972
- 8.263157134822782
sim_gnss_error_en:
- -0.6410737489448215
- 1.1530487210430764
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 0.99
sim_perturbation: ''
