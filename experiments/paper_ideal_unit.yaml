# experiments/paper.yaml with a Kinect that matches its nominal calibration exactly (no
# overlay): what the method errors are when only noise, quantisation and crenels remain.
# `scripts/reproduce` runs it into results/paper_ideal_unit/.
format: lkcalib-experiment/1
targets:
  - name: chessboard
    simulate: sim/paper_chessboard.yaml
  - name: modified
    simulate: sim/paper_modified.yaml
methods: all
extraction:
  plane_threshold: 0.02
  ransac_iterations: 1000
  laser_line_threshold: 0.07
  project_onto_line: true
leave_one_pose_out: true
table3: [chessboard, modified]
figure_pose: 3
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
    laser noise moved with it. With an ideal unit and less laser noise, every method's
    residual on the modified target falls to the depth camera's own: two findings there no
    longer hold (linear worse than every nonlinear method at p < 1e-6, and no significant
    difference among the nonlinear methods: `t` now differs from `rt`; "The paper's findings,
    checked" gives the p-values). With the paper's real unit (`results/paper/`) every finding
    is as before. Reported as measured, not tuned.
  - >-
    **Kinect noise anchored (issue 8).** Until commit 828b3f7 the simulated Kinect used
    simkinect's noise, 2.8 times the random error Khoshelham & Oude Elberink measured on real
    Kinects; it now meets their 1.425e-3 z^2 within 5 % at every pose (`results/sensors/`).
    The laser's dropouts now start at 30 deg instead of being half-way there.
  - >-
    **Extraction (issue 9).** The simulated user's ROI is now the board's imaged box grown by
    25 %, and RANSAC scores its hypotheses on 5 000 points of the ROI before taking the
    winner's inliers from every point.
  - >-
    What moved (in-sample mean orthogonal error, commit 828b3f7 -> 1d4e0ec, `scripts/reproduce`):
    chessboard linear 2.86 -> 1.23 cm, t 0.73 -> 0.52, rt 0.65 -> 0.46, beam 0.65 -> 0.46;
    modified linear 0.65 -> 0.16, t 0.33 -> 0.11, rt 0.29 -> 0.11, beam 0.30 -> 0.11. With an
    ideal unit the depth noise is most of the residual, so it falls by a third or more; `rt`
    against the truth: chessboard 1.15 deg / 21.9 mm -> 1.00 deg / 25.7 mm, modified
    0.27 deg / 7.4 mm -> 0.23 deg / 2.4 mm. At 1d4e0ec the nonlinear methods on the modified
    target did not differ significantly (Table 2, smallest p 0.84), on the chessboard they did
    (t against rt p 0.0006); the laser noise of issue 23 changed the first (above). This is a consequence of the anchored noise, not a tuning to the
    paper's p-value; `results/sweeps/findings/` maps where each finding holds.
  - >-
    **`rt-depth` (issue 10)** on a unit without error, what its two extra parameters cost: on
    the modified target 0.15 deg / 4.5 mm from the truth against `rt`'s 0.23 deg / 2.4 mm
    (scale found 1.00075, offset -0.016 px); on the chessboard 1.25 deg / 3.4 mm against
    1.00 deg / 25.7 mm, its scale pulled 1.3 % off by the crenels. Leave-one-pose-out it is
    0.63 / 0.16 cm against `rt`'s 0.57 / 0.13 cm: with nothing to correct, the unit's
    estimation noise is added to the held-out poses. `results/sweeps/unit_error/` has the
    same comparison over the spread of real units.
  - >-
    **Edge pixels (issue 13).** The Kinect's edge mode no longer puts a pixel on a surface's
    plane past that surface's edge (experiments/paper.yaml, same note). Here it moved last
    digits only (commit 1d4e0ec -> now): `rt-depth` on the chessboard 3.3 -> 3.4 mm from
    the truth, its scales 1.01329 -> 1.01332 (chessboard) and 1.00072 -> 1.00075 (modified).
