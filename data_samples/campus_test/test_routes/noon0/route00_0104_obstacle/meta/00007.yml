ublox_latitude: 34.6941876
ublox_longitude: 137.4206859
wit_EKF_rpy:
- 0.15440687047627047
- -0.16161405894284195
- 18.88343319815663
whill_local_position_xyz:
- 9.547966750176338
- 20.405705515069243
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6512479080587399
whill_steering: 0.01
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.074074074074074
- 8.133333333333333
sim_time: 27.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002228226401536171
- -0.001857399822568638
- 0.016387374866829865
wit_linear_acceleration_xyz:
- 0.005427651445918015
- 0.04564905164495113
- 9.802433781909691
wit_magnetic_field_xyz:
- 41.158223315426326
- -11.048293185416878
- -31.41810170503973
sim_true_position_xy:
- 62.295687601872714
- -90.15018149157736
sim_true_heading: 0.3102437704636367
sim_true_latitude: 34.69418735838779
sim_true_longitude: 137.420679887221
sim_true_wheel_angular_velo:
- 8.087907712540355
- 8.138488980134444
sim_gnss_error_en:
- 0.5479319847781622
- 0.028166691385388215
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.97
sim_perturbation: ''
