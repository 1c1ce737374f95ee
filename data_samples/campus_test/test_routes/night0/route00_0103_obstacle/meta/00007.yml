ublox_latitude: 34.6941897
ublox_longitude: 137.4206738
wit_EKF_rpy:
- -0.12486438459109922
- 0.3399245242246398
- 15.630046806145245
whill_local_position_xyz:
- 9.62509012525971
- 20.319088641677734
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.591090950503323
whill_steering: 0.03
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.133333333333333
- 8.22962962962963
sim_time: 27.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 9.305958065245973e-05
- 0.0028626711907890883
- 0.0042762883829411185
wit_linear_acceleration_xyz:
- -0.03628034789214665
- -0.015297016323245356
- 9.860727403078299
wit_magnetic_field_xyz:
- 41.593939551013925
- -9.088724775034395
- -31.429800117264666
sim_true_position_xy:
- 62.35046164390396
- -90.30063102846857
sim_true_heading: 0.25205272238034393
sim_true_latitude: 34.694186002188886
sim_true_longitude: 137.42068048500687
sim_true_wheel_angular_velo:
- 8.152711539401357
- 8.166978396773
sim_gnss_error_en:
- -0.616937642631473
- 0.4143678373883589
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.98
sim_perturbation: ''
