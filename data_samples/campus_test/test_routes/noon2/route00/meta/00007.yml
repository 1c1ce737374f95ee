ublox_latitude: 34.6958023
ublox_longitude: 137.4186203
wit_EKF_rpy:
- 0.1980108185968892
- 0.1642995481920578
- 114.62301090095876
whill_local_position_xyz:
- 0.8905829834484692
- 0.0007306265177195257
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.00033912868834687316
whill_steering: 0.01
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.296296296296297
- 6.333333333333334
sim_time: 1.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0011502304470070721
- -0.004243774084395434
- -0.003198612780027653
wit_linear_acceleration_xyz:
- 0.20527663063817325
- 0.0323672823202728
- 9.784060048874569
wit_magnetic_field_xyz:
- -0.7693895008539825
- -36.161208700313864
- -32.11916250117306
sim_true_position_xy:
- -126.65484121283195
- 87.4423960916457
sim_true_heading: 1.9782104980923734
sim_true_latitude: 34.69578822301472
sim_true_longitude: 137.41861767853476
sim_true_wheel_angular_velo:
- 6.3094574730602755
- 6.308292996292521
sim_gnss_error_en:
- 0.2398911330178065
- 1.5639951215475962
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
