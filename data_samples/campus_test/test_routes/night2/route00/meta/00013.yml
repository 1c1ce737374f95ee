ublox_latitude: 34.6957764
ublox_longitude: 137.4186019
wit_EKF_rpy:
- 0.031281249547408435
- 0.0843075399820749
- 113.79532364175421
whill_local_position_xyz:
- 2.407702612881826
- 0.021022929901080678
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.005987253990168838
whill_steering: 0.01
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 7.059259259259259
- 6.948148148148149
sim_time: 3.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0003033683037065069
- -0.002570599624722881
- -0.012112102750393452
wit_linear_acceleration_xyz:
- -0.014454572727419315
- -0.00871632300961793
- 9.823383424270547
wit_magnetic_field_xyz:
- 0.1372292894823684
- -34.84072317706753
- -32.34879992082608
sim_true_position_xy:
- -128.03788171256173
- 86.82407637998958
sim_true_heading: 1.9840404618806131
sim_true_latitude: 34.6957826491316
sim_true_longitude: 137.41860258400948
sim_true_wheel_angular_velo:
- 7.03380922835295
- 6.988218278047917
sim_gnss_error_en:
- -0.06312508973181402
- -0.6973401611370624
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
