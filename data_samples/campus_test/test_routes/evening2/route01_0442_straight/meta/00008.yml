ublox_latitude: 34.6939708
ublox_longitude: 137.4206505
wit_EKF_rpy:
- 0.2394978206363027
- 0.06490770180645979
- 102.88452157368714
whill_local_position_xyz:
- 51.92016562229125
- 87.52618377990088
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.08551507563655453
whill_steering: 0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.42962962962963
- 8.281481481481482
sim_time: 112.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002169933867981955
- 0.002172569654426846
- -0.021282853150232504
wit_linear_acceleration_xyz:
- 2.4090525411192033e-05
- 0.014195541093709553
- 9.786722497848318
wit_magnetic_field_xyz:
- 7.318685254409427
- -35.29383143904303
- -31.756283194694305
sim_true_position_xy:
- 59.51214239628165
- -114.89533806699998
sim_true_heading: 1.776848750739628
sim_true_latitude: 34.693964298561966
sim_true_longitude: 137.42064950621966
sim_true_wheel_angular_velo:
- 8.340929458665112
- 8.272603366846178
sim_gnss_error_en:
- 0.090415614398742
- 0.7251204744373395
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.99
sim_perturbation: ''
