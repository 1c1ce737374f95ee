ublox_latitude: 34.6946409
ublox_longitude: 137.4205536
wit_EKF_rpy:
- 0.14485394763135573
- -0.23118174313234738
- -164.36324651785588
whill_local_position_xyz:
- 39.31861393935902
- 13.671473756775466
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5220783838899499
whill_steering: 0.03
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.185185185185185
- 8.325925925925926
sim_time: 44.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0014195838427011657
- -0.0001712768915505795
- 0.012564939201382696
wit_linear_acceleration_xyz:
- -0.02703369026909394
- 0.037807712555850796
- 9.822500108185633
wit_magnetic_field_xyz:
- -23.04995407042788
- -3.816490570786456
- -30.91543908875509
sim_true_position_xy:
- 50.37699857277821
- -41.04335680279567
sim_true_heading: -2.876168080236167
sim_true_latitude: 34.694630022127036
sim_true_longitude: 137.42054981109038
sim_true_wheel_angular_velo:
- 8.193523016229554
- 8.230965051323597
sim_gnss_error_en:
- 0.35040047294618315
- 1.202736878048845
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.98
sim_perturbation: ''
