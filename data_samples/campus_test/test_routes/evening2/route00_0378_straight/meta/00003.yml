ublox_latitude: 34.6948285
ublox_longitude: 137.4206541
wit_EKF_rpy:
- 0.01238100149093119
- -0.21370462570038165
- -71.03611333445738
whill_local_position_xyz:
- 24.00877225943056
- 88.33172009991816
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.09240664618008951
whill_steering: -0.04
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.214814814814815
- 8.281481481481482
sim_time: 95.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 2.9973287984677425e-05
- -0.001394453414830603
- -0.024577426444213055
wit_linear_acceleration_xyz:
- 0.0031895554175118282
- -0.024515726494477554
- 9.792009046897727
wit_magnetic_field_xyz:
- 17.021974944995005
- 22.358256202417305
- -30.92008370024519
sim_true_position_xy:
- 60.39815999853027
- -20.311424203549496
sim_true_heading: -1.2393151191191651
sim_true_latitude: 34.69481690519559
sim_true_longitude: 137.42065918283726
sim_true_wheel_angular_velo:
- 8.331735998896491
- 8.259964677598818
sim_gnss_error_en:
- -0.46860275834077686
- 1.284860055909665
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 1.0
sim_perturbation: ''
