ublox_latitude: 34.6957735
ublox_longitude: 137.4185973
wit_EKF_rpy:
- -0.15125918279515002
- 0.38065854940669097
- 116.472104952537
whill_local_position_xyz:
- 3.4737211945706927
- 0.027900956310755128
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.04735678451740638
whill_steering: 0.18
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.051851851851852
- 7.325925925925926
sim_time: 4.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0033738348019861086
- 0.0020157617195182553
- 0.08366281441729181
wit_linear_acceleration_xyz:
- -0.009556328835755752
- 0.06229093040892794
- 9.800300789519358
wit_magnetic_field_xyz:
- -1.4630871844471787
- -35.61307271146041
- -32.7660266708384
sim_true_position_xy:
- -129.02243482971255
- 86.39020463443585
sim_true_heading: 2.0256130070303584
sim_true_latitude: 34.695778737963735
sim_true_longitude: 137.41859183858185
sim_true_wheel_angular_velo:
- 7.074150356039905
- 7.3401724982695535
sim_gnss_error_en:
- 0.4972397018082455
- -0.5796346113238212
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
