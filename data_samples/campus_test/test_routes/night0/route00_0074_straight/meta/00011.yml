ublox_latitude: 34.6941222
ublox_longitude: 137.4207003
wit_EKF_rpy:
- -0.12535135411933399
- -0.11634206653343124
- 18.213499318820205
whill_local_position_xyz:
- 10.075281112388668
- 12.644861162628473
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6387293589260883
whill_steering: -0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.311111111111112
- 8.266666666666667
sim_time: 21.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0002398079005139305
- 0.0017430729121473282
- -0.04892241210842705
wit_linear_acceleration_xyz:
- -0.013333373399294737
- -0.08105252974878689
- 9.849481029989974
wit_magnetic_field_xyz:
- 41.054739602732646
- -10.624791603623812
- -31.81234765590812
sim_true_position_xy:
- 64.54679710281002
- -97.65004193167736
sim_true_heading: 0.2996631452674512
sim_true_latitude: 34.69411975234002
sim_true_longitude: 137.42070445497137
sim_true_wheel_angular_velo:
- 8.354203232558783
- 8.194547834532502
sim_gnss_error_en:
- -0.37764955321429267
- 0.2757407326562194
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 0.99
sim_perturbation: ''
