ublox_latitude: 34.6957922
ublox_longitude: 137.4185992
wit_EKF_rpy:
- 0.11805261669629695
- 0.2718178975497909
- 115.62431819532816
whill_local_position_xyz:
- 3.2442386975935777
- 0.011756414772786779
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.015704379516586767
whill_steering: 0.12
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.140740740740741
- 7.266666666666667
sim_time: 4.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0003789467704428418
- -0.002423391054529514
- 0.031672347309934595
wit_linear_acceleration_xyz:
- -0.024243829048664223
- 0.057024402883575576
- 9.794362432127732
wit_magnetic_field_xyz:
- -1.9344802042395828
- -36.27801906240516
- -32.87789757142952
sim_true_position_xy:
- -128.8068457071771
- 86.50324759350733
sim_true_heading: 1.9931365831459722
sim_true_latitude: 34.6957797569925
sim_true_longitude: 137.41859419152195
sim_true_wheel_angular_velo:
- 7.1393587212056655
- 7.258588457485375
sim_gnss_error_en:
- 0.4570223429602157
- 1.3830687583103596
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
