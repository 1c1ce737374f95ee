ublox_latitude: 34.6947333
ublox_longitude: 137.4205215
wit_EKF_rpy:
- 0.13971202382957354
- -0.20780089722342707
- 161.950023392776
whill_local_position_xyz:
- 38.360990227471696
- 1.2510623817915818
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.9444895197492603
whill_steering: 0.34
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.125925925925926
- 7.318518518518519
sim_time: 33.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0035907579580561903
- -0.0029678247326721426
- 0.3840328895918976
wit_linear_acceleration_xyz:
- 0.013461768442089652
- 0.41355141764410014
- 9.838874835178595
wit_magnetic_field_xyz:
- -20.409954449449387
- -20.359038774679654
- -31.870246133400144
sim_true_position_xy:
- 47.24210053205751
- -28.9774720308128
sim_true_heading: 2.8252277906161485
sim_true_latitude: 34.694738787637476
sim_true_longitude: 137.42051559770374
sim_true_wheel_angular_velo:
- 6.108620911288924
- 7.342273273461757
sim_gnss_error_en:
- 0.5367840841724181
- -0.6035589451123485
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.34
- 0.81
sim_perturbation: ''
