ublox_latitude: 34.6940758
ublox_longitude: 137.4207275
wit_EKF_rpy:
- 0.02706407188915557
- -0.24250564313988096
- 18.798192751099133
whill_local_position_xyz:
- 10.43948613325115
- 8.661409241730794
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6194881753127992
whill_steering: 0.07
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.155555555555555
- 8.37037037037037
sim_time: 18.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0009124209393590364
- -0.0007888067782073137
- 0.0699268389439662
wit_linear_acceleration_xyz:
- -0.0028709224864443923
- 0.09079958121834421
- 9.822339914498869
wit_magnetic_field_xyz:
- 41.40003522477165
- -11.341088895639757
- -31.748865612703256
sim_true_position_xy:
- 65.82832617906325
- -101.4148376711175
sim_true_heading: 0.28204185550093497
sim_true_latitude: 34.69408581530188
sim_true_longitude: 137.42071844111229
sim_true_wheel_angular_velo:
- 8.163306297775632
- 8.37763111183747
sim_gnss_error_en:
- 0.8303795230190643
- -1.1152852907828468
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.07
- 0.99
sim_perturbation: ''
