#!/usr/bin/python3
"""ctest: the committed results/paper/ against what rt-depth must achieve (issue 10).

On the real-unit experiment (results/paper/, a Kinect with focal 590 px and a 0.25 px
disparity offset): rt-depth within 2.0 deg and 35 mm of the truth on the chessboard and
0.6 deg and 15 mm on the modified target, the unit's focal scale within 1 % and its offset
within 0.1 px on the modified target, and its leave-one-pose-out mean error (both
metrics) no larger than rt's. Reads ground_truth_errors.csv and table1_lopo.csv; the
truth of the unit is the experiment's overlay (experiments/paper.yaml).
Usage: check_depth_unit.py RESULTS_FOLDER
"""
import csv
import os
import sys

TRUE_SCALE = 590.0 / 575.8157


def main(folder):
    errors = {(r["target"], r["method"]): r
              for r in csv.DictReader(open(os.path.join(folder, "ground_truth_errors.csv")))}
    lopo = {(r["target"], r["metric"], r["method"]): float(r["value_cm"])
            for r in csv.DictReader(open(os.path.join(folder, "table1_lopo.csv")))
            if r["stat"] == "mean"}
    checks = []
    for target, rot, trans in (("chessboard", 2.0, 35.0), ("modified", 0.6, 15.0)):
        e = errors[(target, "rt-depth")]
        checks.append((f"{target} rotation {float(e['rot_err_deg']):.3f} <= {rot} deg",
                       float(e["rot_err_deg"]) <= rot))
        checks.append((f"{target} translation {float(e['trans_err_mm']):.2f} <= {trans} mm",
                       float(e["trans_err_mm"]) <= trans))
        for metric in ("orthogonal", "beam"):
            a, b = lopo[(target, metric, "rt-depth")], lopo[(target, metric, "rt")]
            checks.append((f"{target} leave-one-pose-out {metric} {a:.4f} <= rt {b:.4f} cm", a <= b))
    m = errors[("modified", "rt-depth")]
    checks.append((f"modified scale error {float(m['scale_err']):.5f} within 1 % of {TRUE_SCALE:.5f}",
                   abs(float(m["scale_err"])) <= 0.01 * TRUE_SCALE))
    checks.append((f"modified offset error {float(m['offset_err_px']):.4f} within 0.1 px",
                   abs(float(m["offset_err_px"])) <= 0.1))
    failed = 0
    for text, ok in checks:
        print(("ok   " if ok else "FAIL ") + text)
        failed += not ok
    print(f"{len(checks) - failed} of {len(checks)} checks pass")
    return 1 if failed else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))
