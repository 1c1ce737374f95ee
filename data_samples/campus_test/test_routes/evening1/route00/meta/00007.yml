ublox_latitude: 34.6957795
ublox_longitude: 137.4186256
wit_EKF_rpy:
- -0.0971066363378252
- -0.18789019950055139
- 114.18938029156685
whill_local_position_xyz:
- 0.8812155433781016
- 0.003150670704593238
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.004365397008860024
whill_steering: 0.0
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 6.2
- 6.162962962962963
sim_time: 1.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.004001301926319786
- 0.0017524181559563012
- -0.0031134515335654333
wit_linear_acceleration_xyz:
- 0.22108246535066023
- -0.0202647214319402
- 9.817152796634987
wit_magnetic_field_xyz:
- -0.93292576522331
- -35.95256283346036
- -32.436888414462366
sim_true_position_xy:
- -126.64821240935055
- 87.44227872232656
sim_true_heading: 1.9826580506579585
sim_true_latitude: 34.69578822195754
sim_true_longitude: 137.4186177508821
sim_true_wheel_angular_velo:
- 6.208076197015775
- 6.196524773231563
sim_gnss_error_en:
- 0.7218079282350419
- -0.9709801252783508
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
