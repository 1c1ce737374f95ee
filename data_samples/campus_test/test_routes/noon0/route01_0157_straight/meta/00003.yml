ublox_latitude: 34.6946862
ublox_longitude: 137.4205255
wit_EKF_rpy:
- 0.2640295668946444
- 0.0816742157587149
- -163.11863839975112
whill_local_position_xyz:
- 38.76505094201489
- 5.829568836695402
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5175522648697224
whill_steering: -0.04
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.377777777777778
- 8.11111111111111
sim_time: 40.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.006101900430086635
- -0.002431291141759827
- -0.0710173458374586
wit_linear_acceleration_xyz:
- 0.008300704773900196
- -0.044237042232945556
- 9.766058693186606
wit_magnetic_field_xyz:
- -23.774637878758753
- -3.000324669721542
- -31.13987416375004
sim_true_position_xy:
- 48.23242007815777
- -33.73386632511242
sim_true_heading: -2.8741543526570013
sim_true_latitude: 34.69469591208326
sim_true_longitude: 137.4205264057257
sim_true_wheel_angular_velo:
- 8.391393762973616
- 8.16476258431196
sim_gnss_error_en:
- -0.08022578383490325
- -1.072529025933213
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 0.99
sim_perturbation: ''
