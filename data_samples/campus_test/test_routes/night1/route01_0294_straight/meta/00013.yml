ublox_latitude: 34.6942736
ublox_longitude: 137.4206723
wit_EKF_rpy:
- 0.01772084918672867
- -0.010404220187991151
- -163.86148628939407
whill_local_position_xyz:
- 39.50570403319425
- 53.58785417430055
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5641254932144462
whill_steering: 0.0
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.192592592592593
- 8.185185185185185
sim_time: 76.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0013806066899172686
- -0.0011435979174853898
- 0.004221975510518633
wit_linear_acceleration_xyz:
- 0.0017855317946906327
- 0.009642603802945779
- 9.832878212508259
wit_magnetic_field_xyz:
- -23.11508225785933
- -3.7412277607117703
- -31.0715855601095
sim_true_position_xy:
- 62.103353939170695
- -79.35801498217575
sim_true_heading: -2.8422975972616262
sim_true_latitude: 34.69428464210425
sim_true_longitude: 137.42067778890896
sim_true_wheel_angular_velo:
- 8.18890499470227
- 8.205704453932192
sim_gnss_error_en:
- -0.5010965680035634
- -1.2241323060553189
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.97
sim_perturbation: ''
