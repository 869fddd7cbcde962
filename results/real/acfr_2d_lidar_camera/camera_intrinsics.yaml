image_width: 640
image_height: 480
camera_name: camera
camera_matrix:
  rows: 3
  cols: 3
  data: [506.52432726077342, 0, 327.52988553832756, 0, 505.89009431552688, 238.86733062822222, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0.032374883206230609, 1.7013241173877858, 0.0015589827204307222, 0.0048978603017934639, -8.7219875911467959]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
projection_matrix:
  rows: 3
  cols: 4
  data: [506.52432726077342, 0, 327.52988553832756, 0, 0, 505.89009431552688, 238.86733062822222, 0, 0, 0, 1, 0]
