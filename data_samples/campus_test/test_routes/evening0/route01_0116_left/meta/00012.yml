ublox_latitude: 34.6947472
ublox_longitude: 137.4205366
wit_EKF_rpy:
- 0.06668188683147518
- 0.06038310275669836
- 129.21877879596298
whill_local_position_xyz:
- 37.18866232186758
- 0.3513223210468663
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.3734707236740118
whill_steering: 0.4
whill_throttle: 0.79
whill_LR_wheel_angular_velo:
- 6.074074074074074
- 7.125925925925926
sim_time: 32.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0026682151999445334
- -0.0024812963886434595
- 0.3361963962997028
wit_linear_acceleration_xyz:
- 0.0007655314581491088
- 0.34649655449634936
- 9.816610985177517
wit_magnetic_field_xyz:
- -8.690944103104325
- -32.452327883277235
- -32.01734343164642
sim_true_position_xy:
- 48.08420962054034
- -27.763292778416304
sim_true_heading: 2.253995920039057
sim_true_latitude: 34.69474973255966
sim_true_longitude: 137.42052478850542
sim_true_wheel_angular_velo:
- 6.055595905792952
- 7.149151577710271
sim_gnss_error_en:
- 1.079647493859785
- -0.2771139716035133
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.4
- 0.79
sim_perturbation: ''
