ublox_latitude: 34.6957967
ublox_longitude: 137.4185944
wit_EKF_rpy:
- 0.16015186050337377
- -0.0879880713786121
- 116.02722590021763
whill_local_position_xyz:
- 3.4853896416183647
- 0.04047746535868738
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.05035393984574422
whill_steering: 0.17
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 7.0
- 7.362962962962963
sim_time: 4.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.001341331954412888
- -0.0014268924700225575
- 0.06797160111677976
wit_linear_acceleration_xyz:
- -0.007123193378504656
- 0.1034069238855822
- 9.83208921744954
wit_magnetic_field_xyz:
- -1.8443139114394733
- -35.305350568498696
- -31.847685208636474
sim_true_position_xy:
- -129.0342561260566
- 86.37272262239705
sim_true_heading: 2.0284242630481915
sim_true_latitude: 34.69577858037437
sim_true_longitude: 137.41859170956593
sim_true_wheel_angular_velo:
- 7.097074093407483
- 7.334769536875353
sim_gnss_error_en:
- 0.2461504977540801
- 2.0091206370211
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
