site_name: ipclab
site_description: Learn and reproduce DeepIPCv2, an end-to-end LiDAR driving model, with the classical control underneath it made visible.
repo_name: ipclab
docs_dir: docs
strict: true

theme:
  name: material
  font: false  # system fonts: the site works offline
  features:
    - navigation.sections
    - content.code.copy

markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.arithmatex:
      generic: true
  - pymdownx.superfences
  - pymdownx.details

extra_javascript:
  - javascripts/mathjax.js

hooks:
  - docs_build/hooks.py

plugins:
  - search
  - autorefs
  - mkdocs-jupyter:
      include: ["*.ipynb"]  # the executed copies live in .cache/notebooks/NAME-KEY/
      # The hook in docs_build/hooks.py hands mkdocs-jupyter executed copies; nothing executes twice.
      execute: false
      allow_errors: false
      include_source: true
      custom_mathjax_url: ../../javascripts/mathjax/MathJax.js?config=TeX-AMS-MML_HTMLorMML-full,local/ipclab
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          options:
            docstring_style: numpy
            show_source: true
            show_root_heading: true
            heading_level: 1
            members_order: source
            merge_init_into_class: true

nav:
  - Home: index.md
  - Conventions and departures: conventions.md
  - Tutorials:
      - LiDAR projection: notebooks/01_lidar_projection.ipynb
      - Route and commands: notebooks/02_route_and_commands.ipynb
      - EKF heading: notebooks/03_ekf_heading.ipynb
      - PID and Ziegler-Nichols: notebooks/04_pid_ziegler_nichols.ipynb
      - Simulated campus: notebooks/05_simulated_campus.ipynb
      - The DeepIPCv2 network: notebooks/06_deepipcv2_network.ipynb
      - MGN training: notebooks/07_mgn_training.ipynb
      - Offline metrics: notebooks/08_offline_metrics.ipynb
      - The online test: notebooks/09_online_test.ipynb
      - PolarNet, the segmenter: notebooks/10_polarnet.ipynb
      - The camera and TransFuser: notebooks/11_camera_and_transfuser.ipynb
  - API reference:
      - Perception:
          - ipclab.io: api/io.md
          - ipclab.classes: api/classes.md
          - ipclab.projection: api/projection.md
          - ipclab.projection_grid: api/projection_grid.md
          - ipclab.scenes: api/scenes.md
      - PolarNet segmenter:
          - ipclab.polarnet: api/polarnet.md
          - ipclab.polarnet.voxel: api/polarnet.voxel.md
          - ipclab.polarnet.presets: api/polarnet.presets.md
          - ipclab.polarnet.network: api/polarnet.network.md
          - ipclab.polarnet.keymap: api/polarnet.keymap.md
          - ipclab.polarnet.checkpoint: api/polarnet.checkpoint.md
          - ipclab.polarnet.segment: api/polarnet.segment.md
          - ipclab.polarnet.losses: api/polarnet.losses.md
          - ipclab.polarnet.evaluate: api/polarnet.evaluate.md
          - ipclab.polarnet.train: api/polarnet.train.md
          - ipclab.polarnet.figures: api/polarnet.figures.md
          - ipclab.labels: api/labels.md
      - Route and heading:
          - ipclab.geo: api/geo.md
          - ipclab.geodesy: api/geodesy.md
          - ipclab.imu: api/imu.md
          - ipclab.heading_field: api/heading_field.md
          - ipclab.ekf: api/ekf.md
          - ipclab.ekf_config: api/ekf_config.md
          - ipclab.ekf_residual: api/ekf_residual.md
          - ipclab.heading_math: api/heading_math.md
          - ipclab.heading_baselines: api/heading_baselines.md
          - ipclab.heading_gnss: api/heading_gnss.md
          - ipclab.heading_batch: api/heading_batch.md
          - ipclab.heading_sim: api/heading_sim.md
          - ipclab.heading_drive: api/heading_drive.md
      - Vehicle and control:
          - ipclab.vehicle: api/vehicle.md
          - ipclab.whill: api/whill.md
          - ipclab.pid: api/pid.md
          - ipclab.tuning: api/tuning.md
          - ipclab.closed_loop: api/closed_loop.md
          - ipclab.drive: api/drive.md
          - ipclab.drive_gains: api/drive_gains.md
      - Simulated campus:
          - ipclab.layout: api/layout.md
          - ipclab.check: api/check.md
          - ipclab.sim.world: api/sim.world.md
          - ipclab.sim.roads: api/sim.roads.md
          - ipclab.sim.geometry: api/sim.geometry.md
          - ipclab.sim.scenery: api/sim.scenery.md
          - ipclab.sim.actors: api/sim.actors.md
          - ipclab.sim.traffic: api/sim.traffic.md
          - ipclab.sim.density: api/sim.density.md
          - ipclab.sim.lidar: api/sim.lidar.md
          - ipclab.sim.camera: api/sim.camera.md
          - ipclab.sim.camera_light: api/sim.camera_light.md
          - ipclab.sim.png: api/sim.png.md
          - ipclab.sim.sensors: api/sim.sensors.md
          - ipclab.sim.gnss: api/sim.gnss.md
          - ipclab.sim.expert: api/sim.expert.md
          - ipclab.sim.situations: api/sim.situations.md
          - ipclab.sim.recovery: api/sim.recovery.md
          - ipclab.sim.env: api/sim.env.md
          - ipclab.sim.topview: api/sim.topview.md
          - ipclab.sim.recording: api/sim.recording.md
          - ipclab.sim.record: api/sim.record.md
          - ipclab.sim.parallel: api/sim.parallel.md
          - ipclab.sim.windows: api/sim.windows.md
          - ipclab.sim.cut: api/sim.cut.md
          - ipclab.sim.presets: api/sim.presets.md
      - Network, training, evaluation:
          - ipclab.model: api/model.md
          - ipclab.model_config: api/model_config.md
          - ipclab.onnx_export: api/onnx_export.md
          - ipclab.mgn: api/mgn.md
          - ipclab.policy: api/policy.md
          - ipclab.blend: api/blend.md
          - ipclab.dataset: api/dataset.md
          - ipclab.samples: api/samples.md
          - ipclab.synthetic: api/synthetic.md
          - ipclab.train_config: api/train_config.md
          - ipclab.train: api/train.md
          - ipclab.train_rng: api/train_rng.md
          - ipclab.distributed: api/distributed.md
          - ipclab.checkpoint: api/checkpoint.md
          - ipclab.metrics: api/metrics.md
          - ipclab.variants: api/variants.md
          - ipclab.reproduce: api/reproduce.md
          - ipclab.scratch: api/scratch.md
          - ipclab.workers: api/workers.md
          - ipclab.replay: api/replay.md
          - ipclab.agreement: api/agreement.md
          - ipclab.report: api/report.md
          - ipclab.report_tables: api/report_tables.md
          - ipclab.report_figures: api/report_figures.md
      - Camera-LiDAR baselines:
          - ipclab.baselines: api/baselines.md
          - ipclab.baselines.config: api/baselines.config.md
          - ipclab.baselines.resnet: api/baselines.resnet.md
          - ipclab.baselines.gpt: api/baselines.gpt.md
          - ipclab.baselines.parts: api/baselines.parts.md
          - ipclab.baselines.transfuser: api/baselines.transfuser.md
          - ipclab.baselines.latefusion: api/baselines.latefusion.md
          - ipclab.baselines.controller: api/baselines.controller.md
          - ipclab.baselines.dataset: api/baselines.dataset.md
          - ipclab.baselines.train: api/baselines.train.md
          - ipclab.baselines.evaluate: api/baselines.evaluate.md
          - ipclab.baselines.agent: api/baselines.agent.md
          - ipclab.baselines.light: api/baselines.light.md
      - The online test:
          - ipclab.online.safety: api/online.safety.md
          - ipclab.online.drivers: api/online.drivers.md
          - ipclab.online.routes: api/online.routes.md
          - ipclab.online.drive: api/online.drive.md
          - ipclab.online.spec: api/online.spec.md
          - ipclab.online.campaign: api/online.campaign.md
          - ipclab.online.tables: api/online.tables.md
          - ipclab.online.figures: api/online.figures.md
          - ipclab.online.study: api/online.study.md
