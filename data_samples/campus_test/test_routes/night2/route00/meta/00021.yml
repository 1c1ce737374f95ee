ublox_latitude: 34.6957678
ublox_longitude: 137.4185792
wit_EKF_rpy:
- 0.04290749363167329
- 0.23120092130526146
- 123.80792118683807
whill_local_position_xyz:
- 4.536742081424686
- 0.12592237500218154
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.18119982292437997
whill_steering: 0.36
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.874074074074074
- 7.511111111111111
sim_time: 5.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0001420792344359863
- -0.0034989491573304563
- 0.23343262619864452
wit_linear_acceleration_xyz:
- -0.03951683155285364
- 0.257569514643966
- 9.792931321410359
wit_magnetic_field_xyz:
- -5.261780631744637
- -33.094802889323915
- -32.02705650658751
sim_true_position_xy:
- -129.95076120367807
- 85.88460489396056
sim_true_heading: 2.159375270635074
sim_true_latitude: 34.695774180225364
sim_true_longitude: 137.41858170682957
sim_true_wheel_angular_velo:
- 6.811995939836911
- 7.564619342841406
sim_gnss_error_en:
- -0.2271450787622097
- -0.7104244164306692
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
