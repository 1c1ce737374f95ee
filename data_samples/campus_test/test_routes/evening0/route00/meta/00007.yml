ublox_latitude: 34.695773
ublox_longitude: 137.4186209
wit_EKF_rpy:
- -0.025879467984774106
- -0.15798913503346423
- 113.43887057818792
whill_local_position_xyz:
- 0.8895450919750415
- 0.00988168309177561
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.017558504566417027
whill_steering: -0.01
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.296296296296297
- 6.296296296296297
sim_time: 1.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002412331546353524
- -0.0009697111511149417
- 0.007886143655873645
wit_linear_acceleration_xyz:
- 0.238197433380589
- 0.001649305146683374
- 9.823003693261377
wit_magnetic_field_xyz:
- -0.5084890138933521
- -36.99644299937916
- -31.723950350709046
sim_true_position_xy:
- -126.65123450599776
- 87.43419007030806
sim_true_heading: 1.99517943494393
sim_true_latitude: 34.69578814904374
sim_true_longitude: 137.4186177178999
sim_true_wheel_angular_velo:
- 6.3013746379977675
- 6.316375831355027
sim_gnss_error_en:
- 0.29308565364230194
- -1.6860725075629792
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
