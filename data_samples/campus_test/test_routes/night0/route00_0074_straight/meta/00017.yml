ublox_latitude: 34.6941401
ublox_longitude: 137.4206978
wit_EKF_rpy:
- -0.21505928406880442
- 0.2032379365466982
- 16.496471473506155
whill_local_position_xyz:
- 9.992841552923618
- 14.51473116465422
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.608718172111415
whill_steering: 0.05
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.274074074074074
- 8.414814814814815
sim_time: 22.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0007048036988534026
- 0.004200788370626319
- 0.016441581221265298
wit_linear_acceleration_xyz:
- -0.045975795379725355
- -0.01515569001094698
- 9.828759564527981
wit_magnetic_field_xyz:
- 41.54266688243517
- -10.146896529719927
- -30.903191307040068
sim_true_position_xy:
- 64.03823187493819
- -95.85340229665577
sim_true_heading: 0.2697221590309411
sim_true_latitude: 34.694135947800646
sim_true_longitude: 137.4206989046957
sim_true_wheel_angular_velo:
- 8.298276395399657
- 8.351639590634758
sim_gnss_error_en:
- -0.10467410931596069
- 0.45907674437185064
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.05
- 1.0
sim_perturbation: ''
