ublox_latitude: 34.6946822
ublox_longitude: 137.4205443
wit_EKF_rpy:
- 0.06374892351254449
- -0.007270523423201004
- -165.70267394598238
whill_local_position_xyz:
- 38.9292410782767
- 7.009142951812316
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5069004154342134
whill_steering: 0.01
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.14074074074074
- 7.948148148148149
sim_time: 38.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0015484808317349108
- -0.002309513878139204
- -0.042600788166673724
wit_linear_acceleration_xyz:
- -0.009864356302456957
- -0.03758207028739913
- 9.825117101893458
wit_magnetic_field_xyz:
- -22.96086853700791
- -4.590676174394213
- -31.57405313482002
sim_true_position_xy:
- 48.45546288374882
- -34.629611193408344
sim_true_heading: -2.8958406574467306
sim_true_latitude: 34.69468783757048
sim_true_longitude: 137.42052883995007
sim_true_wheel_angular_velo:
- 8.110817609455847
- 7.986513389672885
sim_gnss_error_en:
- 1.413538085708204
- -0.6203811026361364
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.97
sim_perturbation: ''
