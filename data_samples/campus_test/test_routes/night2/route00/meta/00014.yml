ublox_latitude: 34.6957734
ublox_longitude: 137.4185986
wit_EKF_rpy:
- 0.09161652307748568
- 0.1070501121693773
- 113.7451455339588
whill_local_position_xyz:
- 2.671171974162412
- 0.022236929108920476
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.003504372308760309
whill_steering: 0.04
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 7.0962962962962965
- 6.985185185185186
sim_time: 3.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0005463603757378047
- -0.0038032702077036313
- -0.006639674309633096
wit_linear_acceleration_xyz:
- -0.007193112241850486
- 0.0076135044752480025
- 9.796834053234404
wit_magnetic_field_xyz:
- -0.2231132463325137
- -35.54183202492992
- -32.164243221737124
sim_true_position_xy:
- -128.27926384471786
- 86.71863483098615
sim_true_heading: 1.9815829912565963
sim_true_latitude: 34.69578169862104
sim_true_longitude: 137.41859994956098
sim_true_wheel_angular_velo:
- 7.045232881239159
- 7.0260817742622175
sim_gnss_error_en:
- -0.12073005317707491
- -0.921438887830414
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
