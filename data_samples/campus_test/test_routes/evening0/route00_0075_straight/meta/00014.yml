ublox_latitude: 34.6941249
ublox_longitude: 137.4207157
wit_EKF_rpy:
- -0.03911199446473682
- 0.04814248025797601
- 17.91710214489818
whill_local_position_xyz:
- 10.043604821676926
- 13.902674483538615
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.599200469633924
whill_steering: 0.04
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.281481481481482
- 8.274074074074074
sim_time: 22.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0026651161277045487
- -0.0015636972298441717
- -5.026193889945028e-05
wit_linear_acceleration_xyz:
- 0.02506351820774893
- -0.007670117937520997
- 9.842145224000113
wit_magnetic_field_xyz:
- 41.30288267160625
- -10.553544905515052
- -31.534152301036528
sim_true_position_xy:
- 64.22931868322746
- -96.40712456900896
sim_true_heading: 0.26256863850627
sim_true_latitude: 34.69413095637616
sim_true_longitude: 137.4207009901495
sim_true_wheel_angular_velo:
- 8.27913146625386
- 8.27731343762058
sim_gnss_error_en:
- 1.3437260205642352
- -0.6741720530808393
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.99
sim_perturbation: ''
