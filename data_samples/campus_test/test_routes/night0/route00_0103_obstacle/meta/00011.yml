ublox_latitude: 34.6942015
ublox_longitude: 137.4206784
wit_EKF_rpy:
- -0.3589425982934212
- 0.147334344847716
- 17.004192648314493
whill_local_position_xyz:
- 9.589117390600773
- 21.545973058452308
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6153889105363393
whill_steering: 0.05
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.066666666666666
- 8.311111111111112
sim_time: 28.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0004222029451653689
- 0.002467081686945673
- 0.039140824546327675
wit_linear_acceleration_xyz:
- -0.014239836315176831
- -0.012833505757563906
- 9.858329985718804
wit_magnetic_field_xyz:
- 41.45673238977906
- -10.570707083893497
- -31.31254536363095
sim_true_position_xy:
- 62.034550857981394
- -89.11761478195663
sim_true_heading: 0.276060327559676
sim_true_latitude: 34.69419666625816
sim_true_longitude: 137.42067703728355
sim_true_wheel_angular_velo:
- 8.102265066027487
- 8.228491362442696
sim_gnss_error_en:
- 0.12183789802558392
- 0.5376045996496884
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.05
- 0.98
sim_perturbation: ''
