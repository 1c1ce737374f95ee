ublox_latitude: 34.6947288
ublox_longitude: 137.4204872
wit_EKF_rpy:
- -0.18492887329050994
- -0.15077454353781503
- -4.198679805625785
whill_local_position_xyz:
- 5.957363752878506
- 83.62731604828451
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.2362400975634418
whill_steering: -0.26
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.614814814814816
- 7.703703703703704
sim_time: 81.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0038875460131796804
- 0.0027454116208889645
- -0.27337128514730863
wit_linear_acceleration_xyz:
- 0.003541084596568867
- -0.36883518043178354
- 9.790231270345664
wit_magnetic_field_xyz:
- 40.91958760553408
- 0.571733302826303
- -32.37086369786693
sim_true_position_xy:
- 44.08707689316377
- -29.26054094199565
sim_true_heading: -0.1032219501490812
sim_true_latitude: 34.694736236113606
sim_true_longitude: 137.42048116393335
sim_true_wheel_angular_velo:
- 8.622706967459294
- 7.745105411654453
sim_gnss_error_en:
- 0.5560330468136906
- -0.8203562254720774
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.26
- 0.98
sim_perturbation: ''
