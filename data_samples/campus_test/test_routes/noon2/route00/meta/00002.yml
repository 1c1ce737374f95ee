ublox_latitude: 34.695806
ublox_longitude: 137.4186293
wit_EKF_rpy:
- 0.0923704631460456
- 0.38293097402820936
- 114.50029717002195
whill_local_position_xyz:
- 0.057194415747040483
- 5.323837109705386e-05
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0013990028369282273
whill_steering: -0.01
whill_throttle: 0.6
whill_LR_wheel_angular_velo:
- 1.5185185185185186
- 1.5185185185185186
sim_time: 0.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00010734042842302431
- -0.0032732666599736464
- 3.440530655895896e-05
wit_linear_acceleration_xyz:
- 0.42347822672154406
- 0.015679800062889722
- 9.786866196758616
wit_magnetic_field_xyz:
- -1.3269896986882856
- -36.693564527336775
- -32.87324612522204
sim_true_position_xy:
- -125.90666639418177
- 87.76559886137224
sim_true_heading: 1.9791443041682584
sim_true_latitude: 34.6957911365494
sim_true_longitude: 137.41862584412877
sim_true_wheel_angular_velo:
- 1.5066743234070357
- 1.5138628809012231
sim_gnss_error_en:
- 0.32005408916416245
- 1.6449499952970381
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
