ublox_latitude: 34.6939788
ublox_longitude: 137.4206767
wit_EKF_rpy:
- 0.01289692076935652
- 0.05947526500192378
- 108.28753568302263
whill_local_position_xyz:
- 49.437958914057354
- 87.63296445202009
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0027709202717818445
whill_steering: -0.08
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.311111111111112
- 8.177777777777779
sim_time: 110.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0026156652431862343
- 0.001003504812646508
- -0.016423073423453578
wit_linear_acceleration_xyz:
- -0.032363511629658295
- -0.017905457820286564
- 9.769655644713636
wit_magnetic_field_xyz:
- 3.90243678331963
- -34.75574574732291
- -31.860810513795112
sim_true_position_xy:
- 61.90839852869176
- -114.28712043893145
sim_true_heading: 1.864754536427049
sim_true_latitude: 34.69396978106933
sim_true_longitude: 137.42067565862908
sim_true_wheel_angular_velo:
- 8.246205504877453
- 8.189048556058932
sim_gnss_error_en:
- 0.09878310101161532
- 1.0005423703602698
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.08
- 0.98
sim_perturbation: ''
