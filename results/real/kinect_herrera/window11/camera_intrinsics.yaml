image_width: 1280
image_height: 1024
camera_name: camera
camera_matrix:
  rows: 3
  cols: 3
  data: [1056.2651534662916, 0, 627.26664627055902, 0, 1050.0604960957746, 498.87450822468901, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0.28281804327515192, -1.7035948605766384, -0.0083313935101151405, 0.0048732501381161981, 4.4962470300948789]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
projection_matrix:
  rows: 3
  cols: 4
  data: [1056.2651534662916, 0, 627.26664627055902, 0, 0, 1050.0604960957746, 498.87450822468901, 0, 0, 0, 1, 0]
