ublox_latitude: 34.6942013
ublox_longitude: 137.4206639
wit_EKF_rpy:
- -0.04024493285524872
- 0.09867682266548021
- 15.879903020315274
whill_local_position_xyz:
- 9.41113572481504
- 23.478836946828277
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6324951306615312
whill_steering: 0.0
whill_throttle: 0.41
whill_LR_wheel_angular_velo:
- 5.814814814814815
- 5.7555555555555555
sim_time: 30.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0016100677657350888
- -0.002797264984095068
- 0.002776908394787828
wit_linear_acceleration_xyz:
- -0.494629232482036
- -0.006068961900417277
- 9.784628389349061
wit_magnetic_field_xyz:
- 42.07530899027005
- -9.617445687984818
- -32.215970432585756
sim_true_position_xy:
- 61.39361814098182
- -87.22365194850755
sim_true_heading: 0.29505648137269924
sim_true_latitude: 34.694213739024704
sim_true_longitude: 137.42067004236213
sim_true_wheel_angular_velo:
- 5.772454241092403
- 5.770701050504744
sim_gnss_error_en:
- -0.5647293972206819
- -1.3845409601356322
sim_target_speed: 0.4936599013304864
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.41
sim_perturbation: ''
