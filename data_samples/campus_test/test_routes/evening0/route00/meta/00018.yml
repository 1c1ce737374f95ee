ublox_latitude: 34.695761
ublox_longitude: 137.4185914
wit_EKF_rpy:
- -0.15893091758906253
- 0.02989078260064654
- 117.1347263998513
whill_local_position_xyz:
- 3.7661740126482037
- 0.08954332531488915
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.07994594820500103
whill_steering: 0.24
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.02962962962963
- 7.385185185185185
sim_time: 4.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0031850502183765565
- -0.0017680542128837187
- 0.11281586874371703
wit_linear_acceleration_xyz:
- 0.005995915579460826
- 0.09270384647377233
- 9.80496111963045
wit_magnetic_field_xyz:
- -2.792451714292369
- -36.179022217321645
- -31.74128560718754
sim_true_position_xy:
- -129.25835649764255
- 86.2243413046912
sim_true_heading: 2.0573894362608254
sim_true_latitude: 34.69577724279439
sim_true_longitude: 137.41858926373885
sim_true_wheel_angular_velo:
- 7.035469423677025
- 7.3986839433441425
sim_gnss_error_en:
- 0.19937649814002945
- -1.7991676779578882
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
