ublox_latitude: 34.6948154
ublox_longitude: 137.4206724
wit_EKF_rpy:
- 0.23727028869434583
- 0.21974664191111556
- -72.3477162267233
whill_local_position_xyz:
- 25.682723238834726
- 88.99614990636174
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.07718294368360351
whill_steering: 0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.281481481481482
- 8.281481481481482
sim_time: 98.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0005361265662390753
- -0.0024968497875374088
- 0.03753102407237027
wit_linear_acceleration_xyz:
- -0.059822523471003586
- 0.08623933139579243
- 9.803606170016884
wit_magnetic_field_xyz:
- 15.862166905155522
- 22.868690366841584
- -31.491444858047817
sim_true_position_xy:
- 62.17641493006099
- -19.775281228267914
sim_true_heading: -1.2639482427313493
sim_true_latitude: 34.694821738036175
sim_true_longitude: 137.42067859067208
sim_true_wheel_angular_velo:
- 8.228599295086473
- 8.341537966387074
sim_gnss_error_en:
- -0.57071685244604
- -0.7052062097650541
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.99
sim_perturbation: ''
