ublox_latitude: 34.6947528
ublox_longitude: 137.420552
wit_EKF_rpy:
- 0.04632299494903271
- 0.24095005060961266
- 110.17920397853459
whill_local_position_xyz:
- 34.062649659294465
- -0.11094504629709416
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.007166232920308567
whill_steering: -0.02
whill_throttle: 0.79
whill_LR_wheel_angular_velo:
- 6.785185185185186
- 6.651851851851852
sim_time: 31.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002408230775966548
- -0.0022437555737064075
- -0.029214569571621607
wit_linear_acceleration_xyz:
- -0.029986512237011285
- -0.022733126483260854
- 9.772588588857639
wit_magnetic_field_xyz:
- 2.0066666880944557
- -35.54068397292424
- -32.67861265539424
sim_true_position_xy:
- 50.83940746423848
- -26.592953480095236
sim_true_heading: 1.8971368025967834
sim_true_latitude: 34.6947602822019
sim_true_longitude: 137.42055485865848
sim_true_wheel_angular_velo:
- 6.797696446848079
- 6.701167411790757
sim_gnss_error_en:
- -0.263121479014745
- -0.8334374411548715
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.79
sim_perturbation: ''
