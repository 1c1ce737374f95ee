ublox_latitude: 34.6945058
ublox_longitude: 137.4205726
wit_EKF_rpy:
- 0.27576404485086775
- 0.35717967297026904
- 16.973223161332626
whill_local_position_xyz:
- 7.943444257942865
- 57.284518304508964
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6224818271283061
whill_steering: -0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.281481481481482
- 8.303703703703704
sim_time: 57.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0017742998021751974
- -0.0008296700810678523
- 0.0061689360831288
wit_linear_acceleration_xyz:
- -0.005597315996738333
- 0.053206915882533394
- 9.809392133857354
wit_magnetic_field_xyz:
- 41.53483295042226
- -11.07455235692571
- -32.13040349196743
sim_true_position_xy:
- 51.456190939860754
- -54.67306217810334
sim_true_heading: 0.30518189541005514
sim_true_latitude: 34.69450715998071
sim_true_longitude: 137.42056158849158
sim_true_wheel_angular_velo:
- 8.304104712939631
- 8.315015980819464
sim_gnss_error_en:
- 1.0069796641603377
- -0.1507590737748742
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.99
sim_perturbation: ''
