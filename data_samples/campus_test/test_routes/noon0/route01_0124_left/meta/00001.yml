ublox_latitude: 34.69475
ublox_longitude: 137.4205514
wit_EKF_rpy:
- 0.21892190661533945
- 0.04966636829805973
- 109.75600640140512
whill_local_position_xyz:
- 34.31334206987566
- -0.11007657320272723
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -9.652019447526001e-05
whill_steering: 0.0
whill_throttle: 0.79
whill_LR_wheel_angular_velo:
- 6.733333333333333
- 6.6000000000000005
sim_time: 31.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002956276046218898
- -0.001888447008777568
- -0.026126227828055324
wit_linear_acceleration_xyz:
- -0.030680063913483515
- 0.00997250402225997
- 9.757004397991212
wit_magnetic_field_xyz:
- 2.2758473173413827
- -35.40408684762525
- -32.42881331999351
sim_true_position_xy:
- 50.60044770980775
- -26.672868010912502
sim_true_heading: 1.8900584450680986
sim_true_latitude: 34.69475956184115
sim_true_longitude: 137.42055225065928
sim_true_wheel_angular_velo:
- 6.735554507212109
- 6.650110045641108
sim_gnss_error_en:
- -0.07767457942278942
- -1.0574598756362195
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.79
sim_perturbation: ''
