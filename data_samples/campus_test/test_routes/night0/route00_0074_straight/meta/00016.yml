ublox_latitude: 34.6941367
ublox_longitude: 137.4206989
wit_EKF_rpy:
- -0.13462544543510935
- 0.6371547990832702
- 16.33853933424831
whill_local_position_xyz:
- 10.004188533740617
- 14.202020396952749
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6059443043302402
whill_steering: 0.04
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.296296296296296
- 8.4
sim_time: 22.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0009015158812965211
- 0.0025558360299074937
- 0.0031774457083497366
wit_linear_acceleration_xyz:
- -0.021055083171977143
- -0.01805469422821019
- 9.886213732180552
wit_magnetic_field_xyz:
- 41.700759847997396
- -9.522161053450018
- -31.22447497088569
sim_true_position_xy:
- 64.12090640880898
- -96.15436366000516
sim_true_heading: 0.26695582002012186
sim_true_latitude: 34.69413323484281
sim_true_longitude: 137.4206998069717
sim_true_wheel_angular_velo:
- 8.313236971459405
- 8.328020641418876
sim_gnss_error_en:
- -0.0819836367048306
- 0.38055509895334805
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 1.0
sim_perturbation: ''
