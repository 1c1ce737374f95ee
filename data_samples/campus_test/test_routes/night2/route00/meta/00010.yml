ublox_latitude: 34.6957768
ublox_longitude: 137.4186024
wit_EKF_rpy:
- 0.10433146601958701
- -0.01597123726611706
- 114.18184569103582
whill_local_position_xyz:
- 1.6261608606949098
- 0.013112987089577696
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.01256851184907467
whill_steering: -0.02
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 6.888888888888889
- 6.777777777777778
sim_time: 2.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00010127615899036544
- -0.004685170797485589
- 0.002470440957687726
wit_linear_acceleration_xyz:
- 0.05828551608425023
- 0.018963313180710983
- 9.793540134358198
wit_magnetic_field_xyz:
- -1.015292340895941
- -35.45338499899327
- -32.74014452197267
sim_true_position_xy:
- -127.3242105217483
- 87.14047871205493
sim_true_heading: 1.9904445530190964
sim_true_latitude: 34.69578550136191
sim_true_longitude: 137.41861037302795
sim_true_wheel_angular_velo:
- 6.830786247651675
- 6.831040144608063
sim_gnss_error_en:
- -0.7292535216862217
- -0.9599707956655887
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
