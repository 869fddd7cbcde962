image_width: 1280
image_height: 1024
camera_name: camera
camera_matrix:
  rows: 3
  cols: 3
  data: [1060.7979572646871, 0, 625.4606720341468, 0, 1054.4845321818573, 502.06703904710054, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0.30268276662133264, -2.1120490298186674, -0.0081496669319727506, 0.0040592947496541259, 6.7572212737998818]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
projection_matrix:
  rows: 3
  cols: 4
  data: [1060.7979572646871, 0, 625.4606720341468, 0, 0, 1054.4845321818573, 502.06703904710054, 0, 0, 0, 1, 0]
