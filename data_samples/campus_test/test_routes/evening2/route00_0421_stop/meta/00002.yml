ublox_latitude: 34.6948534
ublox_longitude: 137.4207889
wit_EKF_rpy:
- 0.1162962927840831
- -0.26227281935950114
- -71.36753305226566
whill_local_position_xyz:
- 36.399575533515865
- 89.20180588587158
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.08519167330884271
whill_steering: 0.0
whill_throttle: 0.0
whill_LR_wheel_angular_velo:
- 3.4444444444444446
- 3.511111111111111
sim_time: 105.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0003273199344297085
- -0.001151679929204246
- 0.0037441448197512916
wit_linear_acceleration_xyz:
- -0.6551124548587848
- 0.023481552607720894
- 9.805986126486292
wit_magnetic_field_xyz:
- 16.573764469915577
- 22.567436241658058
- -30.326433125256845
sim_true_position_xy:
- 72.30209666957548
- -16.50752019204343
sim_true_heading: -1.2467249240729035
sim_true_latitude: 34.69485119390925
sim_true_longitude: 137.42078910219914
sim_true_wheel_angular_velo:
- 3.4868759483086054
- 3.5079569200975005
sim_gnss_error_en:
- -0.019763983839459612
- 0.23982294724522218
sim_target_speed: 0.0
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.0
sim_perturbation: ''
