format: lkcalib-target/1
kind: charuco
rows: 6
cols: 6
square: 0.125
marker: 0.08
dictionary: DICT_4X4_50
