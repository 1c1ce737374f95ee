ublox_latitude: 34.6957719
ublox_longitude: 137.4185895
wit_EKF_rpy:
- -0.10127969960671164
- 0.43039015748638915
- 114.84874275011107
whill_local_position_xyz:
- 3.4672605216018053
- 0.029569149433297973
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.025285875463430807
whill_steering: 0.19
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 7.044444444444444
- 7.207407407407407
sim_time: 4.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 8.45797633246252e-05
- -0.0021406866181895986
- 0.07320230204705744
wit_linear_acceleration_xyz:
- -0.029201870036273767
- 0.059225031046645164
- 9.803981259719086
wit_magnetic_field_xyz:
- -0.5144464334837867
- -34.94389182053223
- -31.892302518655754
sim_true_position_xy:
- -129.00705003700355
- 86.39671106144871
sim_true_heading: 2.003364375206769
sim_true_latitude: 34.695778796616466
sim_true_longitude: 137.41859200649174
sim_true_wheel_angular_velo:
- 6.997783322352114
- 7.235798167640918
sim_gnss_error_en:
- -0.22877855928850613
- -0.7694214700015157
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
