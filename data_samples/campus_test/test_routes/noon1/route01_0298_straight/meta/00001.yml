ublox_latitude: 34.6943145
ublox_longitude: 137.4206572
wit_EKF_rpy:
- -0.23999540709729425
- -0.06830796136700751
- -163.42117274920187
whill_local_position_xyz:
- 39.383361135731754
- 49.062627530986006
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5635233223597844
whill_steering: 0.01
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.118518518518519
- 8.303703703703704
sim_time: 74.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0022830694195934897
- 0.0011700364156718413
- 0.024908761088342942
wit_linear_acceleration_xyz:
- 0.0006080709925367072
- -0.013704127403090273
- 9.829798047791755
wit_magnetic_field_xyz:
- -23.005455173932532
- -2.875623317391142
- -30.96468911190745
sim_true_position_xy:
- 60.66250383058668
- -74.71837998285592
sim_true_heading: -2.847568583223625
sim_true_latitude: 34.694326465199616
sim_true_longitude: 137.42066206396856
sim_true_wheel_angular_velo:
- 8.15442281949774
- 8.226000870524826
sim_gnss_error_en:
- -0.4423793244056601
- -1.3253758723796372
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.98
sim_perturbation: ''
