ublox_latitude: 34.6957781
ublox_longitude: 137.4186332
wit_EKF_rpy:
- 0.2837165788622867
- 0.3446931040640252
- 114.01497752500336
whill_local_position_xyz:
- 0.45011058015975164
- -0.0006444913433535952
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.001751754100016055
whill_steering: 0.02
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 5.074074074074074
- 5.0814814814814815
sim_time: 1.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0012377259205205386
- -0.0012889849682825019
- 0.00357370955885168
wit_linear_acceleration_xyz:
- 0.4964610319725875
- 0.0507825326126142
- 9.822605660920509
wit_magnetic_field_xyz:
- -0.029768050913885347
- -35.20833244135862
- -32.225006697200676
sim_true_position_xy:
- -126.25714945719675
- 87.61506082979928
sim_true_heading: 1.976533377643757
sim_true_latitude: 34.695789779513284
sim_true_longitude: 137.4186220189498
sim_true_wheel_angular_velo:
- 5.080604521855794
- 5.088384687480656
sim_gnss_error_en:
- 1.0203941488636599
- -1.2946324038546202
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
