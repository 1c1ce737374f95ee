ublox_latitude: 34.6944981
ublox_longitude: 137.4205781
wit_EKF_rpy:
- 0.24785564497930143
- -0.05977392675695923
- 16.091508371720458
whill_local_position_xyz:
- 8.000359119550257
- 56.04806272600462
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6071065271082987
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.185185185185185
- 8.244444444444445
sim_time: 56.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0006934458036067469
- -0.0009057799852496197
- 0.02670471911653511
wit_linear_acceleration_xyz:
- -0.0008551242482871891
- 0.07380873329048684
- 9.830691782580903
wit_magnetic_field_xyz:
- 40.928838355453095
- -9.781685163030986
- -31.917018469339403
sim_true_position_xy:
- 51.822212649515215
- -55.85943190364213
sim_true_heading: 0.2892738372809234
sim_true_latitude: 34.694496465683486
sim_true_longitude: 137.42056558314863
sim_true_wheel_angular_velo:
- 8.209331770498554
- 8.291752681733753
sim_gnss_error_en:
- 1.1432361343103918
- 0.18182361067944036
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
