ublox_latitude: 34.6942924
ublox_longitude: 137.4206689
wit_EKF_rpy:
- 0.026965286241041796
- -0.1214880183467203
- -164.15383903449717
whill_local_position_xyz:
- 39.8015976844626
- 52.36558993340587
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5388914059861125
whill_steering: 0.02
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.437037037037037
- 8.22962962962963
sim_time: 75.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00011844179220621214
- 0.00294764275728986
- 0.002811169483652165
wit_linear_acceleration_xyz:
- 0.020800262748128386
- 0.00798736662409521
- 9.80973569592227
wit_magnetic_field_xyz:
- -22.56942240906755
- -3.516697135789197
- -31.279537502596746
sim_true_position_xy:
- 61.6183294648888
- -77.79594904691587
sim_true_heading: -2.8614683983353992
sim_true_latitude: 34.69429872304677
sim_true_longitude: 137.42067249552116
sim_true_wheel_angular_velo:
- 8.293205735331023
- 8.305582800287668
sim_gnss_error_en:
- -0.3277793246951056
- -0.7050878592856159
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 1.0
sim_perturbation: ''
