ipclab_simulation: 1
ipclab_version: 0.1.0
seed: 0
preset:
  name: samples
  description: 'the bundled test split data_samples/campus_test: windows of the campus
    preset''s test recordings (turns, stops, straight runs)'
  train_routes: 0
  val_routes: 0
  test_routes: 2
  route_length: 249.8
  test_route_length: 162.5
  test_repeats: 3
  max_frames: null
  azimuth_step_deg: 1.0
  labels: false
  first_turn_within: null
  balance_turns: true
  recovery:
    drift_rate: 0.06
    drift_amplitude:
    - 0.15
    - 0.4
    drift_ramp: 1.0
    drift_hold:
    - 1.0
    - 3.0
    lag_rate: 0.03
    lag_frames:
    - 2
    - 4
    lag_duration:
    - 1.0
    - 3.0
    kick_rate: 0.02
    kick_amplitude:
    - 0.3
    - 0.6
    kick_duration: 0.5
    gap: 3.0
    max_offset: 0.8
    offset_horizon: 0.75
    min_speed: 0.8
    end_margin: 15.0
  windows:
    source: campus
    turn_frames: 7
    turn_lead: 4
    stop_frames: 2
    stop_lead: 1
    obstacle_frames: 4
    straight_frames: 9
    rolling_speed: 0.5
    rolling_frames: 40
    future_scans: false
