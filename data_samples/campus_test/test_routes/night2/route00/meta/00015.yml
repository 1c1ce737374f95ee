ublox_latitude: 34.6957754
ublox_longitude: 137.4185964
wit_EKF_rpy:
- 0.1974600276740018
- 0.4642864933977796
- 113.75323316316559
whill_local_position_xyz:
- 2.935475900395569
- 0.023163459433759775
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.00408173511632871
whill_steering: 0.1
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 7.103703703703704
- 7.014814814814815
sim_time: 3.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0007318945378109308
- -0.004570928927143298
- 0.009281157252720433
wit_linear_acceleration_xyz:
- -0.02376837538811566
- 0.04232001967483388
- 9.788783547641074
wit_magnetic_field_xyz:
- -0.1600815027278223
- -35.50115731518378
- -32.40461976291138
sim_true_position_xy:
- -128.52145296078805
- 86.61315287642023
sim_true_heading: 1.9821811565418272
sim_true_latitude: 34.69578074774609
sim_true_longitude: 137.41859730630506
sim_true_wheel_angular_velo:
- 7.036407367616677
- 7.067399379118505
sim_gnss_error_en:
- -0.08566329961201696
- -0.5963467190009683
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
