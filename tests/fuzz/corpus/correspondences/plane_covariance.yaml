format: lkcalib-correspondences/1
units: m
frame_plane: camera
camera_from_depth: {R: [1, 0, 0, 0, 1, 0, 0, 0, 1], t: [0.025, 0, 0]}
poses:
  - id: 0
    plane: {normal: [0.1, 0.0, -0.99498743710662], distance: 1.2}
    laser_points: [[1.1, 0.2], [1.12, 0.1], [1.14, 0.0]]
    plane_covariance: [1e-6, 0, 0, 1e-7, 0, 1e-6, 0, 0, 0, 0, 0, 0, 1e-7, 0, 0, 4e-6]
