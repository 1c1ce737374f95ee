ublox_latitude: 34.6957854
ublox_longitude: 137.4186015
wit_EKF_rpy:
- 0.004973546966302128
- 0.05393082974713705
- 113.04899651377829
whill_local_position_xyz:
- 2.165986531775343
- -0.02110549213895983
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.013553743663960309
whill_steering: 0.01
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 7.014814814814815
- 7.059259259259259
sim_time: 3.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0024562977136564743
- 0.001462081246089717
- -0.00045951705301804357
wit_linear_acceleration_xyz:
- 0.01294948984842428
- 0.0019115852446968343
- 9.851290498529456
wit_magnetic_field_xyz:
- 0.2664909045103061
- -35.389170544086724
- -32.3529443141062
sim_true_position_xy:
- -127.83056793158177
- 86.95733292389893
sim_true_heading: 1.965489446526636
sim_true_latitude: 34.69578385037018
sim_true_longitude: 137.41860484662902
sim_true_wheel_angular_velo:
- 7.038800849603803
- 7.038815314519992
sim_gnss_error_en:
- -0.30886171157964554
- 0.16787813229238974
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
