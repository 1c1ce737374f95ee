ublox_latitude: 34.6957944
ublox_longitude: 137.4185869
wit_EKF_rpy:
- -0.09922212123412918
- 0.3375261910055581
- 119.28919338069733
whill_local_position_xyz:
- 4.056508150959152
- 0.04593839185113224
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.08240136625738406
whill_steering: 0.29
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 7.014814814814815
- 7.488888888888889
sim_time: 4.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0005499513321138219
- -0.0024723808701637906
- 0.14203843909494077
wit_linear_acceleration_xyz:
- -0.002144615139515634
- 0.1394001984991436
- 9.79459711914095
wit_magnetic_field_xyz:
- -3.9820772018763617
- -35.232260283416096
- -32.59090632246638
sim_true_position_xy:
- -129.53867969671043
- 86.15099111487999
sim_true_heading: 2.0596382788522716
sim_true_latitude: 34.69577658155932
sim_true_longitude: 137.4185862042798
sim_true_wheel_angular_velo:
- 6.99977034232455
- 7.4709910348373185
sim_gnss_error_en:
- 0.0626937282382855
- 1.9766818954611158
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
