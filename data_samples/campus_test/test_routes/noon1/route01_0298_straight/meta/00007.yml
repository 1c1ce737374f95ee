ublox_latitude: 34.6943021
ublox_longitude: 137.4206646
wit_EKF_rpy:
- -0.17867313946952468
- -0.09262310470627018
- -162.73184171289054
whill_local_position_xyz:
- 39.37806666484127
- 50.91218731319677
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5754137376872355
whill_steering: -0.02
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.237037037037037
- 8.318518518518518
sim_time: 76.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0027412432585092023
- 0.0032508977979625263
- -0.007276123392853611
wit_linear_acceleration_xyz:
- 0.004710139677131929
- -0.04275868561739931
- 9.78682049547188
wit_magnetic_field_xyz:
- -22.524204420228806
- -2.6530826466737896
- -31.06319217926904
sim_true_position_xy:
- 61.21478647454846
- -76.4777554935854
sim_true_heading: -2.835716713604792
sim_true_latitude: 34.694310605648134
sim_true_longitude: 137.42066809139385
sim_true_wheel_angular_velo:
- 8.272269880480307
- 8.240637960206959
sim_gnss_error_en:
- -0.3165234019669936
- -0.9434588674098402
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 1.0
sim_perturbation: ''
