ublox_latitude: 34.6939706
ublox_longitude: 137.4206571
wit_EKF_rpy:
- -0.13691196524124385
- 0.19283935804644542
- 106.06951309550254
whill_local_position_xyz:
- 53.76839817232726
- 86.3749705993121
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.07362718529260487
whill_steering: -0.09
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.340740740740742
- 8.185185185185185
sim_time: 115.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002657574189386995
- -0.0006277734978730868
- -0.0651201028966313
wit_linear_acceleration_xyz:
- -0.021822933927544735
- -0.10350947110970019
- 9.785187472439889
wit_magnetic_field_xyz:
- 4.0617330489520835
- -35.616967305337965
- -31.48827411576816
sim_true_position_xy:
- 60.08697264948721
- -114.82945027371407
sim_true_heading: 1.8349589433321576
sim_true_latitude: 34.69396489245999
sim_true_longitude: 137.42065577983192
sim_true_wheel_angular_velo:
- 8.36191090310783
- 8.156997117461929
sim_gnss_error_en:
- 0.12304015674020119
- 0.6280427774466812
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.09
- 0.98
sim_perturbation: ''
