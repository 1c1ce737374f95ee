ublox_latitude: 34.6957736
ublox_longitude: 137.418612
wit_EKF_rpy:
- 0.3139760794391893
- 0.19700788355051507
- 114.96115587521821
whill_local_position_xyz:
- 2.7038322618531443
- 0.02043115053149573
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.01714576712620003
whill_steering: 0.05
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 7.0962962962962965
- 7.125925925925926
sim_time: 3.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0005656672088923877
- -0.002873073918824179
- 0.012209562198136906
wit_linear_acceleration_xyz:
- -0.01157973629514953
- 0.06491231499428815
- 9.83043325949556
wit_magnetic_field_xyz:
- -0.8410500295130847
- -36.042075561427204
- -32.510094708719
sim_true_position_xy:
- -128.31699674148575
- 86.7021297064509
sim_true_heading: 1.9960664073055607
sim_true_latitude: 34.695781549834386
sim_true_longitude: 137.4185995377436
sim_true_wheel_angular_velo:
- 7.114546472057915
- 7.151483812819814
sim_gnss_error_en:
- 1.14061437486893
- -0.8802329050611266
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
