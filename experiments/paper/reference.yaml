# The paper's Table 1 (cm): Devaux, Hadj-Abdelkader & Colle, RFIA 2014
# (hal-00989007, Section 3.2; docs/sensors.md). Read by the
# experiment README writer, which sets each of our numbers beside these.
format: lkcalib-reference/1
# The paper's column each of our methods is compared with (rt-ipopt minimises the same
# cost as rt: both against "R & t opt.").
columns: {linear: linear, t: t, rt: rt, rt-ipopt: rt, beam: beam}
table1:   # target -> stat -> metric -> [linear, t opt., R & t opt., beam opt.]
  order: [linear, t, rt, beam]
  chessboard:
    mean: {orthogonal: [11.62, 2.55, 2.33, 2.42], beam: [13.80, 3.00, 2.71, 2.79]}
    std: {orthogonal: [7.11, 1.92, 1.85, 1.79], beam: [9.54, 2.43, 2.45, 2.29]}
    min: {orthogonal: [0.03, 0.03, 0.03, 0.00], beam: [0.03, 0.03, 0.03, 0.00]}
    max: {orthogonal: [26.01, 7.92, 10.58, 8.81], beam: [41.01, 12.49, 15.64, 13.23]}
  modified:
    mean: {orthogonal: [4.66, 1.75, 1.64, 1.71], beam: [6.37, 2.37, 2.30, 2.23]}
    std: {orthogonal: [2.74, 1.27, 1.16, 1.27], beam: [4.01, 1.69, 1.77, 1.54]}
    min: {orthogonal: [0.51, 0.02, 0.04, 0.02], beam: [0.15, 0.02, 0.04, 0.02]}
    max: {orthogonal: [12.35, 6.60, 4.89, 6.66], beam: [16.91, 8.05, 7.71, 6.80]}
