ublox_latitude: 34.6957694
ublox_longitude: 137.4186005
wit_EKF_rpy:
- 0.029098902602415128
- -0.11215115406835673
- 118.24463617123718
whill_local_position_xyz:
- 3.775240902027429
- 0.06172606150987731
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.07553878383767068
whill_steering: 0.25
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 6.874074074074074
- 7.296296296296297
sim_time: 4.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001860792223441518
- -3.806157431523723e-05
- 0.11898272995216018
wit_linear_acceleration_xyz:
- -0.014090180767572905
- 0.13017007300688402
- 9.830927602931336
wit_magnetic_field_xyz:
- -2.890642124634111
- -35.44403579205671
- -30.879918728000334
sim_true_position_xy:
- -129.28245283786194
- 86.24364123945624
sim_true_heading: 2.0531016642880555
sim_true_latitude: 34.6957774167665
sim_true_longitude: 137.41858900074646
sim_true_wheel_angular_velo:
- 6.903310704631332
- 7.289393341486593
sim_gnss_error_en:
- 1.053006787390841
- -0.8918804971096777
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
