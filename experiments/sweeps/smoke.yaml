# The smallest real sweep: 2 settings x 6 trials of 16 simulated poses (the paper's
# chessboard capture, anchored sensors), every method. The sweep tests run it whole, on
# 1 and 2 threads, as shards, on Slurm and killed then resumed, and compare the bytes.
format: lkcalib-sweep/1
description: smoke test of the sweep engine
base:
  simulate: ../sim/paper_chessboard.yaml
extraction:                   # as experiments/paper.yaml
  plane_threshold: 0.02
  ransac_iterations: 1000
  laser_line_threshold: 0.07
  project_onto_line: true
factors:
  - name: noise               # laser and depth random error, x the anchored ("x1") value
    scale: [laser.noise_sigma_near, laser.noise_fraction_far, laser.noise_sigma_max,
            depth_camera.disparity_noise_px]
    values: [1, 2]
trials: 6
methods: all
seed: 1
