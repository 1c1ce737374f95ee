ublox_latitude: 34.695785
ublox_longitude: 137.418628
wit_EKF_rpy:
- 0.1473075816437908
- 0.2249957035910217
- 113.90637561233436
whill_local_position_xyz:
- 0.45138834352433393
- 0.0006409104113090028
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.002435782636158029
whill_steering: 0.0
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 5.066666666666666
- 5.103703703703704
sim_time: 1.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0027679014814098483
- -0.0005924524384186985
- 0.004896473773102383
wit_linear_acceleration_xyz:
- 0.5059684492667499
- 0.027681222287998124
- 9.797936064728095
wit_magnetic_field_xyz:
- -0.643716067096774
- -36.39474833955837
- -31.689199978899662
sim_true_position_xy:
- -126.25670162462482
- 87.61402276773116
sim_true_heading: 1.9803618273154857
sim_true_latitude: 34.69578977015594
sim_true_longitude: 137.41862202383766
sim_true_wheel_angular_velo:
- 5.077480387647071
- 5.091508821689381
sim_gnss_error_en:
- 0.5475133633433196
- -0.5345017828977155
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
