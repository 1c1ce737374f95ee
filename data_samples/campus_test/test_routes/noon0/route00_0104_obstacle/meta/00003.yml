ublox_latitude: 34.6941772
ublox_longitude: 137.4206876
wit_EKF_rpy:
- -0.03661594505900238
- 0.0006693600725084307
- 18.3479753040974
whill_local_position_xyz:
- 9.638676204983593
- 19.1877505350695
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6415972038695281
whill_steering: 0.01
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.177777777777779
- 8.185185185185185
sim_time: 26.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0011542606789142597
- -0.0022901133547223607
- 0.003892478884240734
wit_linear_acceleration_xyz:
- -0.01122599562922202
- -0.0021331157599149483
- 9.833865126841788
wit_magnetic_field_xyz:
- 40.85013888162406
- -11.37684694802141
- -31.8601393019444
sim_true_position_xy:
- 62.66204315070347
- -91.3173200038389
sim_true_heading: 0.3004473795866387
sim_true_latitude: 34.694176837441816
sim_true_longitude: 137.4206838854924
sim_true_wheel_angular_velo:
- 8.193630938372467
- 8.20312629064388
sim_gnss_error_en:
- 0.33763121757097775
- 0.04089074147529772
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.98
sim_perturbation: ''
