ublox_latitude: 34.6939615
ublox_longitude: 137.4206625
wit_EKF_rpy:
- 0.04045102829426861
- 0.018325641939898784
- 104.73968310435521
whill_local_position_xyz:
- 51.727760529971924
- 87.04173186211587
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.05246621946348811
whill_steering: -0.04
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.422222222222222
- 8.200000000000001
sim_time: 112.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001290780449726048
- -0.0018293399315329054
- -0.060402694927035795
wit_linear_acceleration_xyz:
- 0.019091758064922606
- -0.06833588088738701
- 9.787506156765094
wit_magnetic_field_xyz:
- 5.083713696872928
- -35.36766377686451
- -32.06802159487047
sim_true_position_xy:
- 60.44922839884132
- -114.69720028743632
sim_true_heading: 1.819514053787553
sim_true_latitude: 34.693966084578264
sim_true_longitude: 137.42065973344404
sim_true_wheel_angular_velo:
- 8.38280322343669
- 8.19359551536205
sim_gnss_error_en:
- 0.2542481621085141
- -0.5046087568134336
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 1.0
sim_perturbation: ''
