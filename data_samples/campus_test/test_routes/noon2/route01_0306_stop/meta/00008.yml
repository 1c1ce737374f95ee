ublox_latitude: 34.6942635
ublox_longitude: 137.4206974
wit_EKF_rpy:
- 0.15900436773031032
- -0.37371958046445547
- -162.57278629345308
whill_local_position_xyz:
- 39.524126104803855
- 54.92783345613976
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.545211691319946
whill_steering: 0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 6.592592592592593
- 6.6000000000000005
sim_time: 78.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0009601777231300218
- -0.002658168606480352
- 0.018837624817341303
wit_linear_acceleration_xyz:
- 0.4416147803256897
- 0.046602477144475116
- 9.786816263159988
wit_magnetic_field_xyz:
- -22.537470239336702
- -2.9419882531436015
- -30.953210312453013
sim_true_position_xy:
- 62.46615560489995
- -80.47788220384236
sim_true_heading: -2.861026521756744
sim_true_latitude: 34.694274547275775
sim_true_longitude: 137.4206817484021
sim_true_wheel_angular_velo:
- 6.552631296868978
- 6.615985020072786
sim_gnss_error_en:
- 1.4357632023234725
- -1.2296638960392081
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.99
sim_perturbation: ''
