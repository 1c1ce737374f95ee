ublox_latitude: 34.6957746
ublox_longitude: 137.4186165
wit_EKF_rpy:
- 0.36084561614802363
- -0.029144491434619654
- 114.94300124049833
whill_local_position_xyz:
- 2.171758593115947
- 0.012105735810740946
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.014966021890497562
whill_steering: 0.0
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 7.066666666666667
- 7.066666666666667
sim_time: 3.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0006774578079050815
- -0.00024400296843096357
- 0.005578041063465821
wit_linear_acceleration_xyz:
- -0.006096678549512768
- 0.06657870371610035
- 9.857783947051418
wit_magnetic_field_xyz:
- -0.5018885717618844
- -34.941920002901526
- -32.4915330726772
sim_true_position_xy:
- -127.83061664355131
- 86.92149325309097
sim_true_heading: 1.993669595418221
sim_true_latitude: 34.69578352730112
sim_true_longitude: 137.41860484610277
sim_true_wheel_angular_velo:
- 7.0843751519795095
- 7.094095489473889
sim_gnss_error_en:
- 1.067618661095085
- -0.9936276285982292
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
