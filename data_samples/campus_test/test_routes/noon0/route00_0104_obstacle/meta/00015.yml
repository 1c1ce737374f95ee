ublox_latitude: 34.6942115
ublox_longitude: 137.4206808
wit_EKF_rpy:
- 0.04810706691389978
- 0.18891939540714164
- 18.392491121116798
whill_local_position_xyz:
- 9.346597956593762
- 22.825366869881652
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6423836707409618
whill_steering: -0.01
whill_throttle: 0.75
whill_LR_wheel_angular_velo:
- 7.82962962962963
- 7.777777777777778
sim_time: 29.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0007538943595400529
- -0.0004704463552879243
- -0.013195711797447758
wit_linear_acceleration_xyz:
- -0.11007436841248043
- -0.007994993022823756
- 9.79492324619298
wit_magnetic_field_xyz:
- 41.17572107229115
- -11.085933880604008
- -31.385502170047793
sim_true_position_xy:
- 61.54724637638362
- -87.83517635166156
sim_true_heading: 0.3010072826401031
sim_true_latitude: 34.694208226557926
sim_true_longitude: 137.4206717189972
sim_true_wheel_angular_velo:
- 7.839220801372963
- 7.792396670692566
sim_gnss_error_en:
- 0.8361851690145075
- 0.36186154125070963
sim_target_speed: 0.8617714978723958
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.75
sim_perturbation: ''
