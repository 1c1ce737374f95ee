ublox_latitude: 34.694672
ublox_longitude: 137.4205476
wit_EKF_rpy:
- 0.051583091348210576
- 0.37668678298634206
- -165.8220302082628
whill_local_position_xyz:
- 39.01569489699156
- 8.220835124650979
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5048592608640519
whill_steering: 0.06
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.14074074074074
- 8.200000000000001
sim_time: 39.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0019178378696545757
- -0.0034994638816072876
- 0.03184056814407783
wit_linear_acceleration_xyz:
- -0.009081964764474966
- 0.05080660464323338
- 9.831516316833058
wit_magnetic_field_xyz:
- -22.413172827997823
- -4.812785610639141
- -31.076354940958428
sim_true_position_xy:
- 48.742235887958046
- -35.809827209059385
sim_true_heading: -2.89789604448359
sim_true_latitude: 34.69467719874972
sim_true_longitude: 137.42053196970494
sim_true_wheel_angular_velo:
- 8.10797771753595
- 8.221302228616242
sim_gnss_error_en:
- 1.4364126878644121
- -0.5731131177524625
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.06
- 0.99
sim_perturbation: ''
