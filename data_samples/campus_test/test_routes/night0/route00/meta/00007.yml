ublox_latitude: 34.6957903
ublox_longitude: 137.4186205
wit_EKF_rpy:
- -0.21523841895986692
- 0.2048645584376672
- 113.56981534375605
whill_local_position_xyz:
- 0.882916491000055
- -0.00026007027314286916
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.00184626487881502
whill_steering: 0.0
whill_throttle: 0.84
whill_LR_wheel_angular_velo:
- 6.133333333333334
- 6.2
sim_time: 1.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 8.790481527345232e-05
- 0.003631961059909271
- -0.005606691935072947
wit_linear_acceleration_xyz:
- 0.19811507993682392
- -0.042167071083441865
- 9.849602388623214
wit_magnetic_field_xyz:
- -0.4780606390279326
- -36.29192376364603
- -31.14001316107476
sim_true_position_xy:
- -126.64775870450401
- 87.4462828201508
sim_true_heading: 1.9763845694473758
sim_true_latitude: 34.69578825805168
sim_true_longitude: 137.41861775583328
sim_true_wheel_angular_velo:
- 6.1642300978298135
- 6.146137240502041
sim_gnss_error_en:
- 0.2476970965470325
- 0.23139369737779364
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
