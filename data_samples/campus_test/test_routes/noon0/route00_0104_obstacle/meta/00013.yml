ublox_latitude: 34.6942057
ublox_longitude: 137.4206813
wit_EKF_rpy:
- 0.03004431855696641
- -0.005859474689200501
- 18.84508699189494
whill_local_position_xyz:
- 9.39176822963436
- 22.228937717783467
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6507568272028432
whill_steering: -0.01
whill_throttle: 0.92
whill_LR_wheel_angular_velo:
- 8.207407407407407
- 8.162962962962963
sim_time: 29.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0024266538458150876
- -0.0003197864798396398
- -0.018690270572530282
wit_linear_acceleration_xyz:
- 0.02322743078775938
- -0.018612567075967826
- 9.829242939280563
wit_magnetic_field_xyz:
- 40.915582429478384
- -11.571069240165457
- -31.57141937756067
sim_true_position_xy:
- 61.72769918825113
- -88.40816020731
sim_true_heading: 0.30962337700609854
sim_true_latitude: 34.69420306150513
sim_true_longitude: 137.4206736883949
sim_true_wheel_angular_velo:
- 8.238913729871596
- 8.172803762572554
sim_gnss_error_en:
- 0.6978300523570221
- 0.29538127292547034
sim_target_speed: 1.114271120916646
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.92
sim_perturbation: ''
