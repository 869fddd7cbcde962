format: lkcalib-depth-unit/1
source: "seed"
camera: {width: 4, height: 3, fx: 586.45, fy: 583.95, cx: 1.5, cy: 1.0, distortion: plumb_bob, coefficients: [0.0556, -0.1109, -0.0022, -0.005, 0]}
disparity: {c0: 3.125, c1: -0.002859}
sigmas: {fx: 0.19, c0: 0.0004}
