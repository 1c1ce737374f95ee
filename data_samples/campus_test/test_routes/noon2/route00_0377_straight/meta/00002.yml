ublox_latitude: 34.6948228
ublox_longitude: 137.4206714
wit_EKF_rpy:
- 0.08184458179863188
- 0.08296992337005303
- -72.58274898699933
whill_local_position_xyz:
- 22.806986260767477
- 89.24250672593968
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.11701678398462202
whill_steering: -0.01
whill_throttle: 0.96
whill_LR_wheel_angular_velo:
- 8.148148148148149
- 8.133333333333333
sim_time: 94.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0005254566176420257
- -0.0022576964125491385
- -0.013336461714021683
wit_linear_acceleration_xyz:
- -0.025281733562582766
- -0.0008276268832930894
- 9.785660040211223
wit_magnetic_field_xyz:
- 15.55146131677805
- 22.55095618661929
- -31.740938148243178
sim_true_position_xy:
- 60.07390285388839
- -20.422181030478605
sim_true_heading: -1.2482716067090476
sim_true_latitude: 34.694815906820764
sim_true_longitude: 137.42065564390128
sim_true_wheel_angular_velo:
- 8.153952576101378
- 8.116615855283074
sim_gnss_error_en:
- 1.440174943937237
- 0.7700005834812661
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.96
sim_perturbation: ''
