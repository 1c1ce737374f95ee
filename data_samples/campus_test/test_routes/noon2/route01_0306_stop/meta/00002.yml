ublox_latitude: 34.6942743
ublox_longitude: 137.4206945
wit_EKF_rpy:
- 0.06740943165518921
- 0.025483197710877578
- -163.0962569770862
whill_local_position_xyz:
- 39.48985961768984
- 53.89385182803799
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5355676512328182
whill_steering: 0.0
whill_throttle: 0.32
whill_LR_wheel_angular_velo:
- 4.437037037037038
- 4.355555555555556
sim_time: 77.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0002929023065525832
- -0.0024263983252786757
- -0.007830661820481314
wit_linear_acceleration_xyz:
- -0.782138201985215
- 0.006927555207347578
- 9.803860466211407
wit_magnetic_field_xyz:
- -22.891262433530258
- -3.0597051140395486
- -31.462443216403123
sim_true_position_xy:
- 62.18986089797303
- -79.49106521201159
sim_true_heading: -2.8706709041481684
sim_true_latitude: 34.69428344274582
sim_true_longitude: 137.42067873302625
sim_true_wheel_angular_velo:
- 4.40355431483914
- 4.3850114107972145
sim_gnss_error_en:
- 1.44916774249154
- -1.0177810809325272
sim_target_speed: 0.4921909915129155
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.32
sim_perturbation: ''
