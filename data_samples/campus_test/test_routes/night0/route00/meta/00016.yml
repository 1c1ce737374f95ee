ublox_latitude: 34.6957859
ublox_longitude: 137.4185877
wit_EKF_rpy:
- -0.11413152511383515
- 0.4543330813831591
- 114.4669232692524
whill_local_position_xyz:
- 3.1848866042621085
- -0.00581680280309994
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.014589635483536943
whill_steering: 0.13
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 6.962962962962963
- 7.207407407407407
sim_time: 4.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0012749623459596857
- 0.0030395158676580895
- 0.05469452302547228
wit_linear_acceleration_xyz:
- -0.02255953998555265
- 0.03826245507561389
- 9.850840245552979
wit_magnetic_field_xyz:
- -1.210223130926941
- -35.508535300764024
- -30.988757304586823
sim_true_position_xy:
- -128.75576396855172
- 86.54198770135771
sim_true_heading: 1.992767644188219
sim_true_latitude: 34.69578010621336
sim_true_longitude: 137.4185947490264
sim_true_wheel_angular_velo:
- 6.9700917619843885
- 7.144622506038798
sim_gnss_error_en:
- -0.6442532017194186
- 0.6436598518871588
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
