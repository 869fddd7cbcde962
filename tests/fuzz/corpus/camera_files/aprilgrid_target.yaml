format: lkcalib-target/1
kind: aprilgrid
rows: 6
cols: 6
tag: 0.088
spacing: 0.3
