format: lkcalib-dataset/1
source: "imported: laser CSV scan0.txt and 22 more"
laser: {angle_min: -1.5708758831, angle_increment: 0.0058171823620800003, beams: 542, range_min: 0.050000000745099998, range_max: 10}   # rad, m
poses:
  - id: 0
    laser: laser/000.csv
  - id: 1
    laser: laser/001.csv
  - id: 2
    laser: laser/002.csv
  - id: 3
    laser: laser/003.csv
