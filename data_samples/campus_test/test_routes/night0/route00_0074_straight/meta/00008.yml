ublox_latitude: 34.6941136
ublox_longitude: 137.4207096
wit_EKF_rpy:
- -0.1428182776226609
- -0.09687965175196767
- 20.17624712765422
whill_local_position_xyz:
- 10.155592454506762
- 11.713699013333107
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6731698717427583
whill_steering: -0.06
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.311111111111112
- 8.296296296296296
sim_time: 20.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00023550850370660593
- 0.0037846614594497755
- -0.03558198973949993
wit_linear_acceleration_xyz:
- -0.00558637989228922
- -0.06747511574933981
- 9.838595281825148
wit_magnetic_field_xyz:
- 40.4698424312889
- -11.240079456563574
- -31.275740824754894
sim_true_position_xy:
- 64.83825580444942
- -98.53612719896489
sim_true_heading: 0.3341963817161493
sim_true_latitude: 34.69411176489301
sim_true_longitude: 137.420707635844
sim_true_wheel_angular_velo:
- 8.350587235022722
- 8.23342124260338
sim_gnss_error_en:
- 0.17886648244241918
- 0.2019820756574393
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.06
- 1.0
sim_perturbation: ''
