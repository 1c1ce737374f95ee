ublox_latitude: 34.6957687
ublox_longitude: 137.4185985
wit_EKF_rpy:
- -0.08783754408268954
- -0.004530085907426661
- 117.8957324934216
whill_local_position_xyz:
- 3.743047556424753
- 0.043859367560890025
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.07238767273546066
whill_steering: 0.23
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.02962962962963
- 7.377777777777778
sim_time: 4.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002220744039285835
- 0.0024158053599926226
- 0.11492734728562545
wit_linear_acceleration_xyz:
- 0.0007741652412504791
- 0.10694225804781585
- 9.791502779186398
wit_magnetic_field_xyz:
- -2.6994789009975237
- -36.18851767871279
- -32.04212305640697
sim_true_position_xy:
- -129.26405127305566
- 86.26846324056348
sim_true_heading: 2.0508077833805505
sim_true_latitude: 34.69577764052144
sim_true_longitude: 137.41858920157887
sim_true_wheel_angular_velo:
- 7.035934071392952
- 7.40758407308824
sim_gnss_error_en:
- 0.8482041789660758
- -0.9967590332915753
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
