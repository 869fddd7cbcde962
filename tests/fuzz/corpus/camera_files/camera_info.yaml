# The ACFR capture's camera as its authors calibrated it (their README: K and the
# plumb_bob coefficients k1 k2 p1 p2 k3), in the camera_info YAML of ROS camera_calibration.
image_width: 640
image_height: 480
camera_name: acfr_camera
camera_matrix:
  rows: 3
  cols: 3
  data: [519.26845842, 0, 331.11197675, 0, 518.89359517, 229.43433605, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0.11418155, 0.19343114, -0.00268067, 0.00371577, -1.09539701]
