ublox_latitude: 34.6941789
ublox_longitude: 137.4206876
wit_EKF_rpy:
- 0.1259776295535424
- 0.03007963584352128
- 18.390726508706233
whill_local_position_xyz:
- 9.616876420845559
- 19.493641378856953
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6424493089551846
whill_steering: 0.02
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.162962962962963
- 8.177777777777779
sim_time: 27.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0009148192205466531
- -0.0009732924456237788
- 0.006440804305528242
wit_linear_acceleration_xyz:
- -0.005162883076996231
- 0.028871410890961274
- 9.834250313413945
wit_magnetic_field_xyz:
- 40.52919597202698
- -10.621537969051891
- -31.25343025917015
sim_true_position_xy:
- 62.570980193662564
- -91.02390353211653
sim_true_heading: 0.30150950404084664
sim_true_latitude: 34.69417948238821
sim_true_longitude: 137.42068289166474
sim_true_wheel_angular_velo:
- 8.178990460222101
- 8.19615448207107
sim_gnss_error_en:
- 0.4314070050514071
- -0.06178467048133435
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.97
sim_perturbation: ''
