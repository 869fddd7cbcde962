#!/usr/bin/python3
"""results/real/kinect_herrera/README.md from the files scripts/kinect_herrera wrote.

Usage: kinect_herrera_readme.py OUT_FOLDER  (prints the README)
"""
import csv
import os
import re
import sys


def read(folder, name):
    with open(os.path.join(folder, name)) as f:
        return f.read()


def main():
    folder = sys.argv[1]
    rows = list(csv.DictReader(open(os.path.join(folder, "board_planes.csv"))))
    summary = read(folder, "board_planes.txt").strip()
    search = read(folder, "search.txt")
    polygons = read(folder, "polygons.txt")
    found = [r for r in rows if r["found"] == "1"]
    within = [r for r in found if float(r["angle_deg"]) <= 2.0 and float(r["distance_mm"]) <= 20.0]
    missed = [r["id"] for r in rows if r["found"] != "1"]
    off = [r for r in found if r not in within]
    # Per pose: the search's line and the polygon's plane line.
    plane_line = {}
    for line in polygons.splitlines():
        m = re.match(r"pose +(\d+): plane d ([0-9.]+) m, inliers ([0-9.]+) %, rms ([0-9.]+) mm", line)
        if m:
            plane_line[m.group(1)] = (m.group(2), m.group(3), m.group(4))
    reasons = {}
    for line in search.splitlines():
        m = re.match(r"pose +(\d+): skipped: (.*)", line)
        if m:
            reasons[m.group(1)] = m.group(2)
    out = []
    out.append("# A real Kinect v1: the Kinect calibration toolbox's sample data\n")
    out.append("Written by `scripts/kinect_herrera build` (run by `scripts/reproduce` when "
               "`../shared/data/real/kinect_herrera/` is there; kept as committed when not) from "
               "the files beside this one. The data: 38 frames of a checkerboard (8 x 6 inner "
               "corners, 40 mm) glued on a grey plane on a tripod, and 8 frames of a wall, from one "
               "Kinect v1, with the calibration that Herrera, Kannala & Heikkilä's toolbox made of "
               "that unit (`full_set.yml`, `small_set.yml`). The toolbox is a peer here, not the "
               "truth.\n")
    out.append("## Import\n")
    out.append("```\n" + read(folder, "import.txt").strip() + "\n```\n")
    out.append("`lkcalib import --kinect-toolbox` keeps every raw disparity frame and converts it "
               "through the toolbox's own depth unit (`--depth-unit full_set.yml`: its IR lens "
               "`dK`, `dkc`, its disparity model `dc` and its distortion map `dc_beta`, `dc_alpha`; "
               "datasets/README.md, \"The depth unit\").\n")
    out.append("## The board found without an ROI\n")
    out.append("`lkcalib extract` on the import without polygons, given the plane's size "
               "(`experiments/real/kinect_herrera/board.yaml`), against RANSAC inside the toolbox's "
               "hand-drawn polygons (the same extraction, the polygons as ROIs):\n")
    out.append("**" + summary + "** (`board_planes.csv`).\n")
    out.append("| frame | found | angle to the polygon's plane (deg) | distance (mm) | polygon plane: d (m), inliers (%), rms (mm) |")
    out.append("|---|---|---|---|---|")
    for r in rows:
        p = plane_line.get(r["id"], ("", "", ""))
        if r["found"] == "1":
            out.append(f"| {r['id']} | yes | {r['angle_deg']} | {r['distance_mm']} | {p[0]}, {p[1]}, {p[2]} |")
        else:
            out.append(f"| {r['id']} | no | | | {p[0]}, {p[1]}, {p[2]} |")
    out.append("")
    if missed:
        out.append("Frames the search gave up on, with its reason (from `search.txt`):\n")
        for pose in missed:
            out.append(f"- {pose}: {reasons.get(pose, '')}")
        out.append("")
    if off:
        out.append("Frames found but more than 2 deg or 2 cm from the polygon's plane: " +
                   ", ".join(f"{r['id']} ({float(r['angle_deg']):.1f} deg, {float(r['distance_mm']):.0f} mm)" for r in off) +
                   ". `search.txt` names the segment taken and the runner-up for each.\n")
    out.append(f"Of the 38 board frames, {len(found)} were found and {len(within)} are within 2 deg "
               "and 2 cm of the polygon's plane.\n")
    print("\n".join(out))


if __name__ == "__main__":
    main()
