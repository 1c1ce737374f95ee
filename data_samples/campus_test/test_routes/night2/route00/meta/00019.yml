ublox_latitude: 34.6957708
ublox_longitude: 137.4185782
wit_EKF_rpy:
- 0.03763846028062061
- -0.05728617351367751
- 118.17924817944217
whill_local_position_xyz:
- 4.001995955768723
- 0.056760940138300915
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.08277918307389141
whill_steering: 0.28
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 6.977777777777778
- 7.340740740740741
sim_time: 4.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.001805564818720142
- -0.00351569798162604
- 0.15127590998110982
wit_linear_acceleration_xyz:
- -0.012402969322635723
- 0.1672943113286095
- 9.820894043842339
wit_magnetic_field_xyz:
- -2.7225535383308648
- -34.29763695635671
- -32.545720106222085
sim_true_position_xy:
- -129.48729405940804
- 86.1599001098473
sim_true_heading: 2.060962974837924
sim_true_latitude: 34.695776661874056
sim_true_longitude: 137.4185867651055
sim_true_wheel_angular_velo:
- 6.9279761376498215
- 7.4187984515724645
sim_gnss_error_en:
- -0.7877921520004434
- -0.6459479809526878
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
