ublox_latitude: 34.6940881
ublox_longitude: 137.4207269
wit_EKF_rpy:
- 0.01909974224235444
- -0.13752528187691596
- 16.279227341291076
whill_local_position_xyz:
- 10.325140031319789
- 9.038250419190831
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6120599839750893
whill_steering: 0.04
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.066666666666666
- 8.222222222222223
sim_time: 18.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0010373260724770871
- -0.000560449743425828
- 0.05209319293999273
wit_linear_acceleration_xyz:
- 0.0013407036826622444
- 0.06657416327774357
- 9.81676620619747
wit_magnetic_field_xyz:
- 41.06146180413483
- -10.944406773992533
- -31.69581828698941
sim_true_position_xy:
- 65.65375402744418
- -101.056852330168
sim_true_heading: 0.2723572398268752
sim_true_latitude: 34.6940890422964
sim_true_longitude: 137.42071653588414
sim_true_wheel_angular_velo:
- 8.07891705451113
- 8.23822648550127
sim_gnss_error_en:
- 0.9485197645716968
- -0.10763307641453541
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.98
sim_perturbation: ''
