# How this folder was made; the only file that changes from run to run.
command: lkcalib sweep experiments/sweeps/guidance.yaml --out results/sweeps/guidance
lkcalib: lkcalib 0.1.0 (git 9b5c6db4170fd62ff7ea0faedfc38ebcf1cb6e02)
libraries: Ceres 2.1.0, Eigen 3.4.0, PCL 1.13.0, libpng 1.6.39, Boost 1.74.0, Embree 3.13.5
config:
  format: lkcalib-guidance/1
  description: plan's poses against random poses, to a translation 1-sigma of 5 mm
  trials: 50
  seed: 22
  target_sigma_mm: 5
  max_poses: 40
  board: [0.8, 0.8]
  sampler:
    min_distance: 1.2
    max_distance: 3.0
    max_azimuth_deg: 15
    max_yaw_deg: 35
    max_pitch_deg: 25
resolved:
  format: lkcalib-guidance/1
  description: plan's poses against random poses, to a translation 1-sigma of 5 mm
  trials: 50
  seed: 22
  target_sigma_mm: 5
  max_poses: 40
  board:
    - 0.80000000000000004
    - 0.80000000000000004
  sampler:
    min_distance: 1.2
    max_distance: 3
    max_azimuth_deg: 15
    max_yaw_deg: 35
    max_pitch_deg: 25
