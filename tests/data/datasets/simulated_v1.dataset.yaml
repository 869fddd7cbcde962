format: lkcalib-dataset/1
source: "simulated: lkcalib simulate, target modified, seed 2015"
depth_camera: {width: 640, height: 480, fx: 575.81569999999999, fy: 575.81569999999999, cx: 314.5, cy: 235.5, baseline: 0.074999999999999997, depth_scale: 0.001, raw_offset: 1090}   # PNG value x depth_scale = m
laser: {angle_min: -2.0861999999999998, angle_increment: 0.0061358999999999997, beams: 682, range_min: 0.02, range_max: 5.5999999999999996}   # rad, m
ground_truth:
  depth_from_laser: {R: [0, -1, 0, 0, 0, -1, 1, 0, 0], t: [0, 0.10000000000000001, 0]}
poses:
  - id: 0
    depth: depth/000.png
    laser: laser/000.csv
    depth_raw: depth/000_raw.png
    roi: {box: [59, 79, 467, 479]}
    ground_truth:
      plane: {normal: [0.083422615542205425, 0.15248605361598966, 0.98477848812244007], distance: 1.7188308000076167}
      mask: masks/000.png
      laser_beams: [317, 389]
  - id: 1
    depth: depth/001.png
    laser: laser/001.csv
    depth_raw: depth/001_raw.png
    roi: {box: [209, 65, 583, 472]}
    ground_truth:
      plane: {normal: [-0.34546151468660657, 0.20533873145742146, 0.91569227758777816], distance: 1.5918816630935044}
      mask: masks/001.png
      laser_beams: [289, 349]
  - id: 2
    depth: depth/002.png
    laser: laser/002.csv
    depth_raw: depth/002_raw.png
    roi: {box: [207, 78, 566, 452]}
    ground_truth:
      plane: {normal: [0.29531501139520216, -0.094814145894233981, 0.95068360761243731], distance: 1.9143406045992253}
      mask: masks/002.png
      laser_beams: [288, 352]
  - id: 3
    depth: depth/003.png
    laser: laser/003.csv
    depth_raw: depth/003_raw.png
    roi: {box: [0, 7, 492, 479]}
    ground_truth:
      plane: {normal: [0.26455211300253184, -0.21673366421456888, 0.93970138783659463], distance: 1.178520217167}
      mask: masks/003.png
      laser_beams: [317, 403]
  - id: 4
    depth: depth/004.png
    laser: laser/004.csv
    depth_raw: depth/004_raw.png
    roi: {box: [209, 47, 639, 475]}
    ground_truth:
      plane: {normal: [0.32678184366008284, -0.24840678338223468, 0.91187043850747174], distance: 1.6179833813827855}
      mask: masks/004.png
      laser_beams: [272, 345]
