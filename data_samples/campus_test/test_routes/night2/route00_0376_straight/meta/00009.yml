ublox_latitude: 34.6948108
ublox_longitude: 137.4206496
wit_EKF_rpy:
- 0.041064681384091646
- 0.12643765910921645
- -72.5936214467612
whill_local_position_xyz:
- 23.20326463229975
- 88.84330367315413
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.07458116653999473
whill_steering: -0.01
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.362962962962964
- 8.14074074074074
sim_time: 96.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -6.34812159682318e-05
- -0.0031115321887060705
- -0.043618190141570805
wit_linear_acceleration_xyz:
- -0.04392627238384842
- -0.04797472486591836
- 9.835266987477462
wit_magnetic_field_xyz:
- 16.117830478218902
- 23.535141417349966
- -31.763096825781126
sim_true_position_xy:
- 59.79649086110308
- -20.489000709931506
sim_true_heading: -1.2663866968301778
sim_true_latitude: 34.69481530450519
sim_true_longitude: 137.4206526162344
sim_true_wheel_angular_velo:
- 8.324278242811065
- 8.183555335972086
sim_gnss_error_en:
- -0.27677317234966725
- -0.503701293059106
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 1.0
sim_perturbation: ''
