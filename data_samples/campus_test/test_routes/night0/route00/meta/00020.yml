ublox_latitude: 34.6957832
ublox_longitude: 137.4185847
wit_EKF_rpy:
- -0.25383417700022065
- -0.3487153900239733
- 121.29273117822879
whill_local_position_xyz:
- 4.2481100977107005
- 0.060796047510477895
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.13442365873691986
whill_steering: 0.32
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 6.8
- 7.503703703703704
sim_time: 5.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0006042046246848812
- 0.0028632372373733946
- 0.19340602390803402
wit_linear_acceleration_xyz:
- 0.015581534278074932
- 0.16336402253967258
- 9.8623666292094
wit_magnetic_field_xyz:
- -4.6613201039613825
- -34.70819019395718
- -31.40360351014716
sim_true_position_xy:
- -129.7031496461706
- 86.06087917582182
sim_true_heading: 2.1124539023811
sim_true_latitude: 34.69577576924365
sim_true_longitude: 137.41858440925517
sim_true_wheel_angular_velo:
- 6.839171809621866
- 7.46870917664757
sim_gnss_error_en:
- 0.02374747251290238
- 0.8192336819394883
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
