ublox_latitude: 34.6942063
ublox_longitude: 137.4206693
wit_EKF_rpy:
- -0.3120855894029998
- -0.010623642500064048
- 18.854480878755762
whill_local_position_xyz:
- 9.533379910450078
- 22.46571678176845
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6479079858078023
whill_steering: 0.02
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.096296296296297
- 8.311111111111112
sim_time: 29.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0006532069870994065
- 0.0023233664439841453
- 0.04453087193775847
wit_linear_acceleration_xyz:
- -0.009286740860904075
- 0.0020000983441753224
- 9.839107799672957
wit_magnetic_field_xyz:
- 41.19633659085894
- -11.21014543457647
- -31.40312657226243
sim_true_position_xy:
- 61.7699013620961
- -88.2373417924928
sim_true_heading: 0.3085866258722203
sim_true_latitude: 34.6942046013091
sim_true_longitude: 137.42067414899668
sim_true_wheel_angular_velo:
- 8.12498444697364
- 8.264403819055275
sim_gnss_error_en:
- -0.44067854798966993
- 0.18553837625649977
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.98
sim_perturbation: ''
