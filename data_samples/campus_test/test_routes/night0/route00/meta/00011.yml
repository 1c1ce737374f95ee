ublox_latitude: 34.695787
ublox_longitude: 137.4186049
wit_EKF_rpy:
- -0.07305731684460154
- 0.14351735255695106
- 113.2815833990409
whill_local_position_xyz:
- 1.872075464856507
- -0.004057200161798793
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.005336813951329863
whill_steering: 0.01
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 6.8
- 6.866666666666667
sim_time: 2.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00039128721490893866
- 0.003153703798541909
- -0.003760203693014333
wit_linear_acceleration_xyz:
- 0.05309132014734709
- -0.017070761339216065
- 9.855433507864953
wit_magnetic_field_xyz:
- -0.45283201568572096
- -35.77191276104789
- -30.879388986603033
sim_true_position_xy:
- -127.55342817491216
- 87.05932440550737
sim_true_heading: 1.9731774585424997
sim_true_latitude: 34.69578476978519
sim_true_longitude: 137.41860787133976
sim_true_wheel_angular_velo:
- 6.816534286365887
- 6.802212687197465
sim_gnss_error_en:
- -0.2678496368255041
- 0.24659585085690477
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
