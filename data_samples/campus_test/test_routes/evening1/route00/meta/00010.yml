ublox_latitude: 34.695777
ublox_longitude: 137.41862
wit_EKF_rpy:
- -0.002052001455234859
- -0.03733083242477788
- 113.95700965761463
whill_local_position_xyz:
- 1.622378677727414
- 0.005347154681320686
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0015814368722598816
whill_steering: 0.0
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 6.844444444444445
- 6.82962962962963
sim_time: 2.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003725966704792407
- 0.002737081260844782
- 0.00041167489727588977
wit_linear_acceleration_xyz:
- 0.07306533430939546
- -0.00133196282742035
- 9.820745333259676
wit_magnetic_field_xyz:
- -1.0859076998656034
- -36.66709883149032
- -33.05854332545332
sim_true_position_xy:
- -127.32750672465284
- 87.14656602496284
sim_true_heading: 1.979960551664468
sim_true_latitude: 34.69578555623428
sim_true_longitude: 137.41861033705203
sim_true_wheel_angular_velo:
- 6.864558858189296
- 6.854060762370368
sim_gnss_error_en:
- 0.887024634170934
- -0.9447050209721908
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
