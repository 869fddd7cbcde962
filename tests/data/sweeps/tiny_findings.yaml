# The findings sweep cut down for every ctest run: both targets in every trial, 6 poses,
# 2 settings x 2 trials (tests/experiments/sweep_determinism.sh).
format: lkcalib-sweep/1
base:
  simulate: ../../../experiments/sim/paper_chessboard.yaml
  overlay: {poses: 6}
  name: chessboard
  pair: {name: modified, overlay: {target: {pattern: modified}}}
extraction: {plane_threshold: 0.02, ransac_iterations: 200, laser_line_threshold: 0.07}
factors:
  - name: laser_noise
    scale: [laser.noise_sigma_near, laser.noise_fraction_far, laser.noise_sigma_max]
    values: [1, 4]
trials: 2
methods: all
seed: 5
