image_width: 1280
image_height: 1024
camera_name: camera
camera_matrix:
  rows: 3
  cols: 3
  data: [1056.2651534173756, 0, 627.26664615309721, 0, 1050.0604960486144, 498.87450828900398, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0.28281804332960186, -1.7035948598440682, -0.0083313934848460135, 0.0048732500898493849, 4.4962470229110076]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
projection_matrix:
  rows: 3
  cols: 4
  data: [1056.2651534173756, 0, 627.26664615309721, 0, 0, 1050.0604960486144, 498.87450828900398, 0, 0, 0, 1, 0]
