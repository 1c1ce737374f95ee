ublox_latitude: 34.6948316
ublox_longitude: 137.4206934
wit_EKF_rpy:
- 0.16153524571603
- 0.7301778470233895
- -73.68691968964076
whill_local_position_xyz:
- 25.508844691411305
- 89.5398806595016
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.10169441331318349
whill_steering: 0.0
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.096296296296297
- 8.074074074074074
sim_time: 97.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0022199384081984597
- -0.0029791627788393134
- -0.012640881542845348
wit_linear_acceleration_xyz:
- -0.047077591767431086
- 0.01371827064090693
- 9.796613310240323
wit_magnetic_field_xyz:
- 15.306992973933925
- 22.256368384820068
- -32.094253823808735
sim_true_position_xy:
- 62.65648144271178
- -19.581741287453823
sim_true_heading: -1.2646378138481582
sim_true_latitude: 34.69482348263163
sim_true_longitude: 137.42068383011133
sim_true_wheel_angular_velo:
- 8.077664654769483
- 8.047614372026443
sim_gnss_error_en:
- 0.8792455960322894
- 0.9006992682897278
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.98
sim_perturbation: ''
