ublox_latitude: 34.6948178
ublox_longitude: 137.4206849
wit_EKF_rpy:
- 0.11857855210565825
- 0.08922349922555915
- -71.05808391795614
whill_local_position_xyz:
- 26.609276132909283
- 89.07908979253574
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.09938110175395648
whill_steering: -0.01
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.281481481481482
- 8.237037037037037
sim_time: 99.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0002519239208446095
- -0.0030688150391513513
- 0.0201744225239378
wit_linear_acceleration_xyz:
- -0.03746961100133341
- 0.044271446009249725
- 9.791237242792912
wit_magnetic_field_xyz:
- 16.79036572548557
- 23.665951650863313
- -31.20472224534792
sim_true_position_xy:
- 63.059843461510866
- -19.483531507073724
sim_true_heading: -1.2417006581596965
sim_true_latitude: 34.69482436789808
sim_true_longitude: 137.42068823239424
sim_true_wheel_angular_velo:
- 8.229571554132848
- 8.290523107717961
sim_gnss_error_en:
- -0.3032585646534319
- -0.7330888439358483
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.98
sim_perturbation: ''
