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
  - Where did it go (0.2.0): where-did-it-go.md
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
      - Algorithm 1 in closed loop: notebooks/12_algorithm1_closed_loop.ipynb
  - API reference: []  # generated from the package tree by docs_build/hooks.py
