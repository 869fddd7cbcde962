%YAML:1.0
dK: !!opencv-matrix
   rows: 3
   cols: 3
   dt: f
   data: [ 586.450240, 0.000000, 1.5, 0.000000, 583.951573, 1.0, 0.000000, 0.000000, 1.000000 ]
dkc: !!opencv-matrix
   rows: 1
   cols: 5
   dt: f
   data: [ 0.055624, -0.110859, -0.002227, -0.004955, 0.000000 ]
dc: !!opencv-matrix
   rows: 1
   cols: 2
   dt: f
   data: [ 3.124994, -0.002859 ]
dc_alpha: !!opencv-matrix
   rows: 1
   cols: 2
   dt: f
   data: [ 2.633635, 0.003853 ]
dc_beta: !!opencv-matrix
   rows: 3
   cols: 4
   dt: f
   data: [ 1.2, 0.45, 0.06, -0.21, 1.0, 0.0, -0.7, 2.5, 0.1, 0.2, 0.3, 0.4 ]
dR: !!opencv-matrix
   rows: 3
   cols: 3
   dt: f
   data: [ 0.999987, -0.002177, 0.004673, 0.002255, 0.999856, -0.016820, -0.004636, 0.016830, 0.999848 ]
dt: !!opencv-matrix
   rows: 3
   cols: 1
   dt: f
   data: [ -0.024883, 0.000514, -0.002233 ]
err_dc: !!opencv-matrix
   rows: 1
   cols: 2
   dt: f
   data: [ 0.001188, 0.000001 ]
