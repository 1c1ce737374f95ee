ublox_latitude: 34.6948365
ublox_longitude: 137.4206929
wit_EKF_rpy:
- 0.0006377138407825847
- 0.21830962449544
- -72.41235574582409
whill_local_position_xyz:
- 28.019133827001873
- 88.59525852078748
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.06749172310960627
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.133333333333333
- 8.296296296296296
sim_time: 98.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0009275987973471165
- -0.0019154976081817688
- 0.01181105634885898
wit_linear_acceleration_xyz:
- -0.026338385466758932
- 0.018498698739672935
- 9.828644614363446
wit_magnetic_field_xyz:
- 15.39572083825953
- 22.363742529975394
- -30.412865719181454
sim_true_position_xy:
- 64.2498826020354
- -19.099573147481895
sim_true_heading: -1.26410446243916
sim_true_latitude: 34.69482782893522
sim_true_longitude: 137.4207012204589
sim_true_wheel_angular_velo:
- 8.23115025131896
- 8.27825542772792
sim_gnss_error_en:
- -0.7599585422152785
- 0.9614288514914192
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
