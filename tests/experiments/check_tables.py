#!/usr/bin/python3
"""Independent check of an experiment folder: recompute every statistic of table1.csv,
table2.csv and table3.csv from errors.csv with numpy and scipy.stats.kruskal (not the
project's C++), and compare.

Usage: /usr/bin/python3 tests/experiments/check_tables.py RESULTS_FOLDER
Prints 'N passed, N failed' and exits 1 on any mismatch.
"""
import csv
import math
import os
import sys
from collections import defaultdict

import numpy as np
from scipy.stats import kruskal


def check_folder(folder, suffix, check):
    """The tables of one sample: in sample (suffix "") or leave-one-pose-out ("_lopo")."""
    samples = defaultdict(list)
    with open(os.path.join(folder, "errors" + suffix + ".csv")) as f:
        for row in csv.DictReader(f):
            samples[(row["target"], row["method"], row["metric"])].append(float(row["error_m"]))

    with open(os.path.join(folder, "table1" + suffix + ".csv")) as f:
        for row in csv.DictReader(f):
            x = np.array(samples[(row["target"], row["method"], row["metric"])])
            stat = {"mean": x.mean(), "std": x.std(ddof=1), "min": x.min(), "max": x.max()}[row["stat"]]
            check(abs(100 * stat - float(row["value_cm"])) < 1e-4, (suffix, row))
    with open(os.path.join(folder, "table2" + suffix + ".csv")) as f:
        for row in csv.DictReader(f):
            a = samples[(row["target"], row["method_a"], row["metric"])]
            b = samples[(row["target"], row["method_b"], row["metric"])]
            h, p = kruskal(a, b)
            check(math.isclose(h, float(row["H"]), rel_tol=1e-9, abs_tol=1e-9) and
                  math.isclose(p, float(row["p"]), rel_tol=1e-7, abs_tol=1e-300), (row, h, p))
    targets = sorted({k[0] for k in samples})
    table3 = os.path.join(folder, "table3" + suffix + ".csv")
    if os.path.exists(table3) and len(targets) >= 2:
        with open(os.path.join(folder, "run.yaml")) as f:
            names = [line.split(":", 1)[1].strip() for line in f if line.strip().startswith("- name:")]
        with open(table3) as f:
            for row in csv.DictReader(f):
                a = samples[(names[0], row["method"], row["metric"])]
                b = samples[(names[1], row["method"], row["metric"])]
                h, p = kruskal(a, b)
                check(math.isclose(h, float(row["H"]), rel_tol=1e-9, abs_tol=1e-9) and
                      math.isclose(p, float(row["p"]), rel_tol=1e-7, abs_tol=1e-300), (row, h, p))


def main(folder):
    passed = failed = 0

    def check(ok, what):
        nonlocal passed, failed
        if ok:
            passed += 1
        else:
            failed += 1
            print("MISMATCH", what)

    check_folder(folder, "", check)
    lopo = os.path.join(folder, "errors_lopo.csv")
    check(os.path.exists(lopo), "errors_lopo.csv missing")
    if os.path.exists(lopo):
        check_folder(folder, "_lopo", check)
    print(f"{passed} passed, {failed} failed")
    return 1 if failed or not passed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
