ublox_latitude: 34.6939653
ublox_longitude: 137.420621
wit_EKF_rpy:
- 0.0122734883812624
- 0.19742744023731323
- 105.48966358322673
whill_local_position_xyz:
- 55.03202867173552
- 87.30370378826166
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.03376156200432244
whill_steering: 0.0
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.303703703703704
- 8.325925925925926
sim_time: 115.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0013101313803555912
- 0.002125916496407421
- 0.02501326816047581
wit_linear_acceleration_xyz:
- -0.03370145802035995
- 0.033042692884157954
- 9.780523007080022
wit_magnetic_field_xyz:
- 5.114200861850329
- -34.81655458273452
- -31.850626868498566
sim_true_position_xy:
- 56.481905751789874
- -115.57386200400278
sim_true_heading: 1.8288302850723275
sim_true_latitude: 34.693958182322795
sim_true_longitude: 137.42061643464524
sim_true_wheel_angular_velo:
- 8.23616754703796
- 8.317273272111276
sim_gnss_error_en:
- 0.4145433905545651
- 0.7920649382746916
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.99
sim_perturbation: ''
