# Where the paper's findings hold (the sweep issue's deliverable 6): both targets in every
# trial (the chessboard capture and the same with the modified target: same seed, so the
# same poses), varying the laser's random error (x the anchored value), the points a pose
# (the board's width: the beams that cross it) and the poses. findings.csv gives, per
# setting, the share of the trials in which each finding holds (eval/findings.h):
#   linear_worse:T      linear worse than every nonlinear method (Kruskal-Wallis p < 1e-6)
#   nonlinear_alike:T   no pair of nonlinear methods differs (p > 0.05, both metrics)
#   modified_better     the modified target's mean error below the chessboard's, every method
#   rt_error_below_crenel:T  rt within the paper's 5.76 cm crenel of the true translation
format: lkcalib-sweep/1
description: where the paper's findings hold
base:
  simulate: ../sim/paper_chessboard.yaml
  name: chessboard
  pair: {name: modified, overlay: {target: {pattern: modified}}}
extraction:                   # as experiments/paper.yaml
  plane_threshold: 0.02
  ransac_iterations: 1000
  laser_line_threshold: 0.07
  project_onto_line: true
factors:
  - name: laser_noise
    scale: [laser.noise_sigma_near, laser.noise_fraction_far, laser.noise_sigma_max]
    values: [0.5, 1, 2, 4]
  - name: board_width         # m: about 25 beams a pose at 0.5 m wide, 40 at 0.8 m (2 m away)
    key: target.width
    values: [0.5, 0.8]
  - key: poses
    values: [8, 16, 32]
trials: 8
methods: all
seed: 6
