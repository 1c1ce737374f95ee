ipclab_simulation: 1
ipclab_version: 0.1.0
seed: 0
preset:
  name: samples
  description: the bundled test split data_samples/campus_test (1 route x 9)
  train_routes: 0
  val_routes: 0
  test_routes: 1
  route_length: 40.0
  test_route_length: 40.0
  test_repeats: 3
  max_frames: 24
  azimuth_step_deg: 1.0
  labels: false
  first_turn_within: 6.5
