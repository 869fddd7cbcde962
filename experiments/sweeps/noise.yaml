# Every method against the truth as the sensors' random error grows: the paper's chessboard
# capture (16 poses) with the laser's and the Kinect's random error scaled together from
# x0.25 to x4 of the anchored ("x1") values (results/sensors/).
format: lkcalib-sweep/1
description: laser and depth noise scaled x0.25 ... x4
base:
  simulate: ../sim/paper_chessboard.yaml
extraction: {plane_threshold: 0.02, ransac_iterations: 1000, laser_line_threshold: 0.07, project_onto_line: true}
factors:
  - name: noise
    scale: [laser.noise_sigma_near, laser.noise_fraction_far, laser.noise_sigma_max,
            depth_camera.disparity_noise_px]
    values: [0.25, 0.5, 1, 2, 4]
trials: 10
methods: all
seed: 11
