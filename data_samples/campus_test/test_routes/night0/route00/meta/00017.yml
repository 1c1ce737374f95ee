ublox_latitude: 34.6957853
ublox_longitude: 137.4185886
wit_EKF_rpy:
- -0.15691689544982318
- 0.29032308260448897
- 115.53961042663708
whill_local_position_xyz:
- 3.4503986261230226
- 0.00020105410988562077
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.031714246426134726
whill_steering: 0.18
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 6.9259259259259265
- 7.251851851851852
sim_time: 4.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0005450682455886507
- 0.002713694044114935
- 0.07885461420458365
wit_linear_acceleration_xyz:
- -0.027665281571933965
- 0.056789464918237914
- 9.845266899172044
wit_magnetic_field_xyz:
- -1.7003094227010924
- -35.03228639059616
- -31.508544669238244
sim_true_position_xy:
- -128.99648369455812
- 86.43159588196994
sim_true_heading: 2.009839598285346
sim_true_latitude: 34.69577911107957
sim_true_longitude: 137.4185921218084
sim_true_wheel_angular_velo:
- 6.93780193955406
- 7.194615595090455
sim_gnss_error_en:
- -0.3206485620410685
- 0.690098433449512
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
