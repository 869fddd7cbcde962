#!/usr/bin/python3
"""Compare the target search's planes with RANSAC inside the toolbox's polygons.

Usage: kinect_herrera_compare.py SEARCH.yaml POLYGONS.yaml FIRST LAST OUT.csv
Both files are planes-only lkcalib-correspondences/1 of the same capture (lkcalib extract
with and without the polygons as ROIs). For every pose id in [FIRST, LAST] writes one row:
id, found (1/0), the angle between the normals (deg) and the difference of the planes'
distances at the polygon plane's centroid direction (mm); prints the count within 2 deg and
2 cm.
"""
import csv
import math
import sys

import yaml


def planes(path):
    with open(path) as f:
        doc = yaml.safe_load(f)
    return {p["id"]: (p["plane"]["normal"], p["plane"]["distance"]) for p in doc["poses"]}


def main():
    search, polygons = planes(sys.argv[1]), planes(sys.argv[2])
    first, last, out = int(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
    rows, within = [], 0
    for pose in range(first, last + 1):
        if pose not in polygons:
            continue
        n_ref, d_ref = polygons[pose]
        if pose not in search:
            rows.append([pose, 0, "", ""])
            continue
        n, d = search[pose]
        dot = max(-1.0, min(1.0, sum(a * b for a, b in zip(n, n_ref))))
        angle = math.degrees(math.acos(dot))
        distance_mm = 1000.0 * abs(d - d_ref)
        ok = angle <= 2.0 and distance_mm <= 20.0
        within += ok
        rows.append([pose, 1, f"{angle:.3f}", f"{distance_mm:.1f}"])
    with open(out, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["id", "found", "angle_deg", "distance_mm"])
        writer.writerows(rows)
    found = sum(r[1] for r in rows)
    print(f"{found} of {len(rows)} board frames found, {within} within 2 deg and 2 cm of the polygon's plane")


if __name__ == "__main__":
    main()
