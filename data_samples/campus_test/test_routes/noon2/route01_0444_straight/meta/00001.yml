ublox_latitude: 34.6939666
ublox_longitude: 137.4206866
wit_EKF_rpy:
- 0.09102848833364
- 0.14044186713748505
- 107.15168984937603
whill_local_position_xyz:
- 49.8598653786855
- 87.08086122031614
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.01364611998527492
whill_steering: -0.03
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.296296296296296
- 8.325925925925926
sim_time: 111.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.001244951598357355
- -0.004504317613011593
- 0.03161234425334808
wit_linear_acceleration_xyz:
- 0.020510825474634287
- 0.05509450285928447
- 9.764117398757026
wit_magnetic_field_xyz:
- 4.292650841676832
- -36.34703692858546
- -32.77651068460789
sim_true_position_xy:
- 62.242368188999954
- -114.18097872002102
sim_true_heading: 1.8585415961534224
sim_true_latitude: 34.69397073784121
sim_true_longitude: 137.42067930352982
sim_true_wheel_angular_velo:
- 8.24589515110735
- 8.341873883748073
sim_gnss_error_en:
- 0.6730436160750755
- -0.4639870598561381
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 1.0
sim_perturbation: ''
