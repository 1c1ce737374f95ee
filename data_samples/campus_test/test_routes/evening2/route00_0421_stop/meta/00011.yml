ublox_latitude: 34.6948532
ublox_longitude: 137.4207959
wit_EKF_rpy:
- 0.20361040976868192
- -0.17770373449171234
- -71.19840436865195
whill_local_position_xyz:
- 36.748519764679884
- 89.23233924438772
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.08863462532743238
whill_steering: -0.01
whill_throttle: 0.6
whill_LR_wheel_angular_velo:
- 1.5555555555555556
- 1.6074074074074074
sim_time: 108.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0009824054860813104
- -0.001222562641524416
- -0.0031018475322108826
wit_linear_acceleration_xyz:
- 0.4637707156977252
- 0.03487386775619857
- 9.81362012659735
wit_magnetic_field_xyz:
- 15.956046410970618
- 22.099413549706753
- -30.69594921623149
sim_true_position_xy:
- 72.64210049524647
- -16.39247403398741
sim_true_heading: -1.24286520003816
sim_true_latitude: 34.694852230944356
sim_true_longitude: 137.4207928129972
sim_true_wheel_angular_velo:
- 1.5922720645378823
- 1.5927678414748114
sim_gnss_error_en:
- 0.2861387131456319
- 0.10224408418478265
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.6
sim_perturbation: ''
