ublox_latitude: 34.6942913
ublox_longitude: 137.4206651
wit_EKF_rpy:
- 0.12375000487580914
- 0.028118559044396713
- -164.15207595371146
whill_local_position_xyz:
- 39.79157877900805
- 52.05322278881062
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.538881631755154
whill_steering: 0.02
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.444444444444445
- 8.22962962962963
sim_time: 75.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0006425467334136876
- 0.0036521516650903675
- -0.003232258931601155
wit_linear_acceleration_xyz:
- -0.01594457904534848
- 0.017086148941920794
- 9.84889177380977
wit_magnetic_field_xyz:
- -23.768345688960206
- -3.165479746750874
- -31.088103839536576
sim_true_position_xy:
- 61.532418808488345
- -77.49713253475639
sim_true_heading: -2.8614651990083857
sim_true_latitude: 34.69430141667023
sim_true_longitude: 137.4206715579237
sim_true_wheel_angular_velo:
- 8.289004605961297
- 8.274697941173875
sim_gnss_error_en:
- -0.593482602275488
- -1.1180107162851927
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 1.0
sim_perturbation: ''
