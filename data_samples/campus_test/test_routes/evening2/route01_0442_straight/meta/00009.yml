ublox_latitude: 34.6939721
ublox_longitude: 137.4206475
wit_EKF_rpy:
- 0.14629855770328684
- -0.013016865252380104
- 102.59912527107716
whill_local_position_xyz:
- 52.23143615831068
- 87.49880818586419
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.08943280565339615
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.377777777777778
- 8.266666666666667
sim_time: 112.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0013199348890751941
- 0.0027942664009649072
- -0.011970893757033207
wit_linear_acceleration_xyz:
- -0.03110957917170032
- 0.00996835723424376
- 9.78817158540599
wit_magnetic_field_xyz:
- 6.86887036004618
- -35.0550986333284
- -31.458712770874698
sim_true_position_xy:
- 59.20747013919335
- -114.9583286668906
sim_true_heading: 1.7729386777728777
sim_true_latitude: 34.69396373076416
sim_true_longitude: 137.42064618106986
sim_true_wheel_angular_velo:
- 8.304492243717382
- 8.270353207721119
sim_gnss_error_en:
- 0.11906051785168063
- 0.9231434905906459
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
