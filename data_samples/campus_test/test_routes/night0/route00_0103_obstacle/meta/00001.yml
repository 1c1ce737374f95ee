ublox_latitude: 34.6941752
ublox_longitude: 137.4206821
wit_EKF_rpy:
- -0.08193624838630802
- 0.20139883887646468
- 18.14302693561214
whill_local_position_xyz:
- 9.690257276497352
- 18.493321172503645
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.635384597670181
whill_steering: -0.05
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.103703703703705
- 8.05925925925926
sim_time: 26.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00017286424533893548
- 0.0037572885908350585
- -0.04246859295366563
wit_linear_acceleration_xyz:
- -0.03466033833714935
- -0.06458148548042508
- 9.860438643082917
wit_magnetic_field_xyz:
- 41.39618704891298
- -10.588057655009676
- -31.212205386143093
sim_true_position_xy:
- 62.83179428466432
- -92.05827309806664
sim_true_heading: 0.2961057849330184
sim_true_latitude: 34.69417015826621
sim_true_longitude: 137.42068573807944
sim_true_wheel_angular_velo:
- 8.13337260403035
- 7.992689794454385
sim_gnss_error_en:
- -0.32947406009501456
- 0.5563888408942536
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.05
- 0.97
sim_perturbation: ''
