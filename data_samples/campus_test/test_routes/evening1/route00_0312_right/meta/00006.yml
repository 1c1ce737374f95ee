ublox_latitude: 34.6947009
ublox_longitude: 137.4204885
wit_EKF_rpy:
- 0.08968667510263052
- -0.16373853909430655
- 16.46972171837719
whill_local_position_xyz:
- 5.6872830399308745
- 81.5000039060378
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5965672057982156
whill_steering: -0.2
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.4
- 8.081481481481482
sim_time: 79.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00344382221276388
- 0.002979330179698445
- -0.09097465162874559
wit_linear_acceleration_xyz:
- 0.005815674515492777
- -0.09977176229054582
- 9.811048865079387
wit_magnetic_field_xyz:
- 40.82608437445245
- -10.206413009404935
- -32.60985333164729
sim_true_position_xy:
- 44.31303787674398
- -31.400166839946323
sim_true_heading: 0.2574797048361468
sim_true_latitude: 34.69471694889982
sim_true_longitude: 137.42048362994694
sim_true_wheel_angular_velo:
- 8.422421789614528
- 8.11441140722181
sim_gnss_error_en:
- 0.4436338567255043
- -1.777795342400717
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.2
- 1.0
sim_perturbation: ''
