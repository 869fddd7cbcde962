# The paper's Section 3: both targets captured with the same rig, every method, Tables 1-3
# and Figure 6. `scripts/reproduce` runs it into results/paper/.
#
# The sim configs model a Kinect that matches its nominal calibration exactly. The
# paper's was a real unit, converted by a driver with the nominal constants, so the
# overlay below gives this unit its own (Basalt-style overlay, same for both targets):
#   unit_fx/unit_fy 590 px   real units have 571-594 px against the nominal 575.8 (docs/sensors.md)
#   unit_disparity_offset_px 0.25  puts 4 m off by ~9 cm, the size of the error of the
#                            common raw-to-metres fit (docs/sensors.md, "off by ~10 cm at 4 m")
# Both values are one plausible unit, not measured ones (uncertain). Without them
# (experiments/paper_ideal_unit.yaml) the nonlinear methods' errors are 5-13 times smaller
# than the paper's.
format: lkcalib-experiment/1
targets:
  - name: chessboard
    simulate: sim/paper_chessboard.yaml   # relative to this file
    overlay: &real_unit {depth_camera: {unit_fx: 590, unit_fy: 590, unit_disparity_offset_px: 0.25}}
  - name: modified
    simulate: sim/paper_modified.yaml
    overlay: *real_unit
methods: all
extraction:
  plane_threshold: 0.02       # m, RANSAC plane inliers (Kinect steps are 3-25 mm at 1-3 m)
  ransac_iterations: 1000
  laser_line_threshold: 0.07  # m, keeps crenels of the paper's 5.76 cm on the target line
  project_onto_line: true     # the paper corrects the laser points onto their fitted line
leave_one_pose_out: true
table3: [chessboard, modified]  # Table 3 compares these two
figure_pose: 3                  # the pose shown in Figures 1, 2 and 4
reference: paper/reference.yaml   # the paper's Table 1, set beside ours in the README
findings_map: results/sweeps/findings/   # where each finding holds (experiments/sweeps/findings.yaml)
notes:
  - >-
    **Laser noise measured on a real URG-04LX (issue 23).** Until commit 7807a24 the
    simulated laser's random error read the datasheet's accuracy as 2 sigma (5 mm to 1 m,
    0.5 % of range beyond: 10 mm at 2 m). It is now what `lkcalib laser-noise` measures on a
    real URG-04LX recording (`results/sensors/urg04lx_noise/`): 3 mm to 1 m, 0.33 % of range
    beyond, at most 4.6 mm, within 2 % of the recording at 0.5-3 m
    (`results/sensors/sensor_fidelity.csv`); the datasheet's reading is
    `experiments/sim/overlays/urg04lx_datasheet.yaml`. Every number below that depends on
    laser noise moved with it; every finding holds or fails as before.
  - >-
    **Kinect noise anchored (issue 8).** Until commit 828b3f7 the simulated Kinect used
    simkinect's noise (1/6 px of disparity noise, 0.5 px shifting the whole ray), whose random
    error about a plane is 2.8 times what Khoshelham & Oude Elberink measured on real Kinects.
    It now has 0.05 px of disparity noise and Nguyen et al.'s 0.8 px lateral noise moving edges
    only, which meets 1.425e-3 z^2 within 5 % at every pose of both captures
    (`results/sensors/`); simkinect's values are `experiments/sim/overlays/simkinect.yaml`.
    The laser's dropouts now start at 30 deg (a tenth of their maximum there) instead of being
    half-way at 30 deg.
  - >-
    **Extraction (issue 9).** The simulated user's ROI is now the board's imaged box (its
    corners through the camera), grown by 25 %, instead of the rendered mask's box, and RANSAC
    scores its hypotheses on 5 000 points of the ROI (an even stride) before taking the
    winner's inliers from every point: the same plane to within the noise, five times faster.
  - >-
    What moved (in-sample mean orthogonal error, commit 828b3f7 -> 1d4e0ec, `scripts/reproduce`):
    chessboard linear 10.38 -> 10.23 cm, t 1.75 -> 1.74, rt 1.54 -> 1.44, beam 1.54 -> 1.45;
    modified linear 8.18 -> 7.84, t 1.58 -> 1.50, rt 1.09 -> 0.99, beam 1.08 -> 0.96. The
    residuals drop little because the unit error of this experiment, not the noise, dominates
    them; `rt`'s distance to the truth moved from 14.32 deg / 234.7 mm to 11.05 deg / 325.4 mm
    (chessboard) and from 7.57 deg / 167.6 mm to 7.07 deg / 173.3 mm (modified): still hidden
    behind a 1-1.4 cm residual. The nonlinear methods still differ (Table 2), so the paper's
    "no significant difference" stays not reproduced.
  - >-
    **Where the paper's findings hold**: `results/sweeps/findings/` (`findings.csv`,
    `findings.png`, and its README) maps, over laser noise, board width and poses, the share of
    trials in which each finding holds, both targets in every trial.
  - >-
    **`rt-depth` (issue 10).** A method beyond the paper that estimates the unit's focal scale
    and disparity offset with R and t (README, "The depth unit's own error"). On this unit
    it is 1.78 deg / 8.0 mm from the truth on the chessboard (`rt` 11.14 deg / 326.9 mm) and
    0.23 deg / 7.8 mm on the modified target (`rt` 7.07 deg / 173.3 mm), where it finds the
    scale to 0.02 % (1.02439 against 1.02463) and the offset to 0.017 px (0.233 against
    0.250); on the chessboard the crenels bias its scale by 1.6 % (1.04117). Its mean
    orthogonal error is 0.40 / 0.12 cm in sample and 0.58 / 0.17 cm leave-one-pose-out
    (`rt` 2.62 / 1.50 cm). The paper's findings below are checked on the paper's methods
    only; `ground_truth_errors.csv` has every method against the truth.
  - >-
    **Edge pixels (issue 13).** The Kinect's edge mode moved a pixel onto the surface its
    jittered ray hit by meeting that surface's plane with the pixel's own ray, even when that
    point was off the surface: seen from below, a table top's underside put points in free
    space up to 11 cm in front of the table. It now keeps the jittered ray's depth there (the
    edge moved onto the pixel, at the edge's depth). At the board's borders this moved the
    last digits (commit 1d4e0ec -> now): chessboard t 1.74 -> 1.73 cm, beam 1.45 -> 1.44,
    `rt` 11.05 deg / 325.4 mm -> 11.14 deg / 326.9 mm from the truth, `rt-depth` 1.74 deg /
    7.8 mm -> 1.78 deg / 8.0 mm; the modified target's errors to the truth are unchanged.
