ublox_latitude: 34.6947024
ublox_longitude: 137.4204848
wit_EKF_rpy:
- -0.08407030934239257
- 0.31575506925301794
- 14.35795572306743
whill_local_position_xyz:
- 6.207403625509763
- 81.32002406703604
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5914175385642804
whill_steering: -0.11
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.251851851851852
- 8.207407407407407
sim_time: 76.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0010366658584888416
- 0.002860257728045661
- -0.037306139894183306
wit_linear_acceleration_xyz:
- 0.001261097998436057
- -0.05947544553559303
- 9.85196669887425
wit_magnetic_field_xyz:
- 41.38394491716396
- -8.769410596288388
- -32.87919136790659
sim_true_position_xy:
- 44.43969856351823
- -31.943363877838877
sim_true_heading: 0.2649286256859984
sim_true_latitude: 34.694712052359776
sim_true_longitude: 137.42048501228578
sim_true_wheel_angular_velo:
- 8.265392371603141
- 8.144321078011298
sim_gnss_error_en:
- -0.019920626791275278
- -1.0737934680660282
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.11
- 0.99
sim_perturbation: ''
