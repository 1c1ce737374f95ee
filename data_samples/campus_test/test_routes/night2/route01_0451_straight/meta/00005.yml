ublox_latitude: 34.6939738
ublox_longitude: 137.4206675
wit_EKF_rpy:
- -0.07198979861918103
- -0.353421119135063
- 108.40074071323806
whill_local_position_xyz:
- 52.53126249399494
- 86.43529256073825
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.03310383677718639
whill_steering: -0.06
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.214814814814815
- 8.237037037037037
sim_time: 114.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003081813315679121
- -0.0009096144471290514
- -0.010183564550600498
wit_linear_acceleration_xyz:
- 0.004842504310858718
- -0.024277479170618736
- 9.791455892894223
wit_magnetic_field_xyz:
- 3.014955915470829
- -35.077639528243566
- -32.12499599915614
sim_true_position_xy:
- 61.27403874524618
- -114.47689932008308
sim_true_heading: 1.8747989692622316
sim_true_latitude: 34.69396807038581
sim_true_longitude: 137.42066873531132
sim_true_wheel_angular_velo:
- 8.250077867484764
- 8.219350610211789
sim_gnss_error_en:
- -0.11230202162600444
- 0.6341156043650285
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.06
- 0.99
sim_perturbation: ''
