# The smoke sweep cut down for every ctest run: 4 simulated poses a trial, 2 settings x
# 2 trials (tests/experiments/sweep_determinism.sh).
format: lkcalib-sweep/1
base:
  simulate: ../../../experiments/sim/paper_chessboard.yaml
  overlay: {poses: 5}
extraction: {plane_threshold: 0.02, ransac_iterations: 200, laser_line_threshold: 0.07}
factors:
  - name: noise
    scale: [laser.noise_sigma_near, laser.noise_fraction_far, laser.noise_sigma_max,
            depth_camera.disparity_noise_px]
    values: [1, 2]
trials: 2
methods: all
seed: 4
