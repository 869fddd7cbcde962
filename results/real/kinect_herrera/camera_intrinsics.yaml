image_width: 1280
image_height: 1024
camera_name: camera
camera_matrix:
  rows: 3
  cols: 3
  data: [1060.7979575007848, 0, 625.46067253096589, 0, 1054.4845324084436, 502.06703875056775, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0.30268276478095002, -2.1120490089553239, -0.0081496670751553917, 0.0040592949573894392, 6.757221209848205]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
projection_matrix:
  rows: 3
  cols: 4
  data: [1060.7979575007848, 0, 625.46067253096589, 0, 0, 1054.4845324084436, 502.06703875056775, 0, 0, 0, 1, 0]
