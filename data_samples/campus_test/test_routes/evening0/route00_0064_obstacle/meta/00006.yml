ublox_latitude: 34.6940729
ublox_longitude: 137.4207315
wit_EKF_rpy:
- 0.21905895498147396
- -0.32893482103889315
- 16.88001587570067
whill_local_position_xyz:
- 10.459554073446581
- 8.041093565552329
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.587467614434788
whill_steering: 0.08
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.162962962962963
- 8.333333333333334
sim_time: 17.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0009434898148478498
- -0.00038513862289693394
- 0.058945074226191746
wit_linear_acceleration_xyz:
- 0.0008401994110982032
- 0.10995282485318486
- 9.823160758821135
wit_magnetic_field_xyz:
- 41.599639131915396
- -10.696605929989133
- -31.621539938221797
sim_true_position_xy:
- 65.99120211227356
- -102.01344269019152
sim_true_heading: 0.2500033332127862
sim_true_latitude: 34.69408041929279
sim_true_longitude: 137.42072021867057
sim_true_wheel_angular_velo:
- 8.161424796779341
- 8.346621729711305
sim_gnss_error_en:
- 1.0303041612949166
- -0.830671742857058
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.08
- 1.0
sim_perturbation: ''
