ublox_latitude: 34.6947139
ublox_longitude: 137.420503
wit_EKF_rpy:
- 0.2082839591773944
- -0.02216970425894031
- 16.152224693194007
whill_local_position_xyz:
- 6.914115843539016
- 80.99976403949302
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6019083246860526
whill_steering: -0.16
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.385185185185186
- 8.155555555555555
sim_time: 77.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0013809158184176459
- -0.0024797040814888214
- -0.0666988629677514
wit_linear_acceleration_xyz:
- -0.04064050003645646
- -0.04872227662915732
- 9.830916396413842
wit_magnetic_field_xyz:
- 40.69393742362741
- -9.871297962985606
- -31.810316193118734
sim_true_position_xy:
- 44.404148794460845
- -31.923652294212953
sim_true_heading: 0.2915373078221659
sim_true_latitude: 34.69471223004722
sim_true_longitude: 137.42048462429875
sim_true_wheel_angular_velo:
- 8.419384235178331
- 8.196399970193603
sim_gnss_error_en:
- 1.6811320308518487
- 0.18272204070405654
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.16
- 0.99
sim_perturbation: ''
