ublox_latitude: 34.694674
ublox_longitude: 137.4205351
wit_EKF_rpy:
- 0.18180231439546138
- -0.12483214517172644
- -161.4639704063406
whill_local_position_xyz:
- 39.30984170054832
- 9.021028480972076
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5661569064190433
whill_steering: 0.05
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.133333333333333
- 8.496296296296297
sim_time: 40.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.001532164891108138
- 0.00011767201259159799
- 0.07792520395335005
wit_linear_acceleration_xyz:
- -0.023006412881693326
- 0.12605592904771631
- 9.839617839965776
wit_magnetic_field_xyz:
- -23.228831581595568
- -2.4513317906250536
- -30.411249078989883
sim_true_position_xy:
- 48.9569404824454
- -36.6414784567771
sim_true_heading: -2.8323491307150848
sim_true_latitude: 34.69466970199556
sim_true_longitude: 137.42053431292925
sim_true_wheel_angular_velo:
- 8.157020844422043
- 8.400761815403664
sim_gnss_error_en:
- 0.06813178289151417
- 0.4759218673738381
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.05
- 0.98
sim_perturbation: ''
