ublox_latitude: 34.6957765
ublox_longitude: 137.4186245
wit_EKF_rpy:
- 0.3202441908225922
- 0.07703354740927194
- 114.43808948603858
whill_local_position_xyz:
- 1.1320528375645926
- 0.00022863470744968701
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0055221173673586175
whill_steering: 0.01
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 6.622222222222223
- 6.637037037037038
sim_time: 2.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001254379535384446
- -0.0028432511824229767
- 0.015135973514961765
wit_linear_acceleration_xyz:
- 0.13123443293514295
- 0.06900412367011811
- 9.82514311796432
wit_magnetic_field_xyz:
- -0.5665714392406315
- -35.4541957937327
- -32.33976036454522
sim_true_position_xy:
- -126.87926780168358
- 87.34550275988845
sim_true_heading: 1.9840122684910089
sim_true_latitude: 34.69578734956267
sim_true_longitude: 137.41861522913882
sim_true_wheel_angular_velo:
- 6.6243461445321845
- 6.672238892305023
sim_gnss_error_en:
- 0.8498607423229917
- -1.2078163757097662
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
