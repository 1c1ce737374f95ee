ublox_latitude: 34.6957964
ublox_longitude: 137.4185994
wit_EKF_rpy:
- 0.0476088561750088
- 0.06924907317404783
- 117.34974572924706
whill_local_position_xyz:
- 3.7538254336149595
- 0.056918700269043124
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.073210502820123
whill_steering: 0.23
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.940740740740741
- 7.4
sim_time: 4.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.001043526623925811
- -0.000538990175910933
- 0.10063242155284624
wit_linear_acceleration_xyz:
- -0.011863436138711164
- 0.11927827721228285
- 9.81564408712603
wit_magnetic_field_xyz:
- -2.476890470408272
- -35.31052204755854
- -31.9680782890261
sim_true_position_xy:
- -129.27540079060597
- 86.2507111228631
sim_true_heading: 2.051353735363702
sim_true_latitude: 34.695777480497334
sim_true_longitude: 137.418589077712
sim_true_wheel_angular_velo:
- 7.028101866228533
- 7.370173457347023
sim_gnss_error_en:
- 0.9443436881771786
- 2.1028194802226436
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
