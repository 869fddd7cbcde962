# How this folder was made; timing.csv and this file change from run to run.
command: lkcalib sweep experiments/sweeps/crlb_poses.yaml --out results/sweeps/crlb_poses
lkcalib: lkcalib 0.1.0 (git 9b5c6db4170fd62ff7ea0faedfc38ebcf1cb6e02)
libraries: Ceres 2.1.0, Eigen 3.4.0, PCL 1.13.0, libpng 1.6.39, Boost 1.74.0, Embree 3.13.5
config:
  format: lkcalib-sweep/1
  generate:
    poses: 16
    points: 80
    min_distance: 1
    max_distance: 3
    max_tilt_deg: 30
    max_azimuth_deg: 20
    target_size: 0.80000000000000004
    range_noise: 0.005
    normal_noise_deg: 0
    distance_noise: 0
    rig_perturbation_deg: 3
    rig_perturbation_m: 0.029999999999999999
  loss: none
  factors:
    - name: poses
      key:
        - poses
      values:
        - 8
        - 16
        - 32
        - 64
        - 128
        - 256
  trials: 50
  methods:
    - linear
  seed: 2
