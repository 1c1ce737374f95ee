ublox_latitude: 34.6948172
ublox_longitude: 137.4206678
wit_EKF_rpy:
- 0.16876210960230645
- -0.10041038735536216
- -72.21613903047744
whill_local_position_xyz:
- 22.198742516302406
- 89.1692604572548
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.12235093958243866
whill_steering: -0.02
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.207407407407407
- 8.200000000000001
sim_time: 94.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00015425901591332807
- -0.0030290538501674268
- -0.011012536740502442
wit_linear_acceleration_xyz:
- -0.027307281888562983
- 0.0167486250379802
- 9.778687730127755
wit_magnetic_field_xyz:
- 15.618882422489792
- 22.303023395487223
- -32.34038490015785
sim_true_position_xy:
- 59.49372261841389
- -20.617990380926116
sim_true_heading: -1.2425711852771824
sim_true_latitude: 34.69481414177281
sim_true_longitude: 137.4206493118262
sim_true_wheel_angular_velo:
- 8.216740545379215
- 8.189001576924294
sim_gnss_error_en:
- 1.6936054882298381
- 0.33950574005087863
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.97
sim_perturbation: ''
