#!/usr/bin/python3
"""results/real/kinect_herrera/README.md from the files scripts/kinect_herrera wrote.

Usage: kinect_herrera_readme.py OUT_FOLDER DATA_FOLDER  (prints the README)
"""
import csv
import os
import re
import sys


def read(folder, name):
    with open(os.path.join(folder, name)) as f:
        return f.read()


def toolbox_matrix(path, key):
    """The data of an !!opencv-matrix of the toolbox's YAML (save_calib_yml.m's layout)."""
    text = open(path).read()
    m = re.search(r"^" + key + r": !!opencv-matrix.*?data: \[([^\]]*)\]", text, re.S | re.M)
    return [float(x) for x in m.group(1).split(",")]


def view_rms(text):
    return {int(m.group(1)): float(m.group(2))
            for m in re.finditer(r"pose +(\d+): \d+ points, rms ([0-9.]+) px", text)}


def intrinsics_section(folder, data):
    text = read(folder, "camera_intrinsics.txt")
    ours = {}
    for key in ("fx", "fy", "cx", "cy"):
        m = re.search(r"^  " + key + r" = ([-0-9.]+) \+- ([0-9.]+) px", text, re.M)
        ours[key] = (float(m.group(1)), float(m.group(2)))
    rms = re.search(r"reprojection rms ([0-9.]+) px over (\d+) views", text)
    views = [float(v) for v in re.findall(r"pose +\d+: 48 points, rms ([0-9.]+) px", text)]
    out = ["## The colour camera's intrinsics\n",
           "`lkcalib camera-intrinsics` on the 38 colour frames (1280 x 1024) with the board of "
           "`experiments/real/kinect_herrera/target.yaml` (8 x 6 inner corners, 40 mm): "
           f"reprojection rms {rms.group(1)} px over {rms.group(2)} views, each view "
           f"{min(views):.3f}-{max(views):.3f} px (`camera_intrinsics.txt`). Against the toolbox's "
           "`rK1` (the toolbox fits the colour camera jointly with the depth camera):\n",
           "| | lkcalib (1-sigma) | full_set.yml | difference | small_set.yml | difference |",
           "|---|---|---|---|---|---|"]
    index = {"fx": 0, "fy": 4, "cx": 2, "cy": 5}
    full = toolbox_matrix(os.path.join(data, "full_set.yml"), "rK1")
    small = toolbox_matrix(os.path.join(data, "small_set.yml"), "rK1")
    for key in ("fx", "fy", "cx", "cy"):
        value, sigma = ours[key]
        a, b = full[index[key]], small[index[key]]
        if key in ("fx", "fy"):
            da, db = f"{100 * (value - a) / a:+.2f} %", f"{100 * (value - b) / b:+.2f} %"
        else:
            da, db = f"{value - a:+.1f} px", f"{value - b:+.1f} px"
        out.append(f"| {key} | {value:.2f} ({sigma:.2f}) | {a:.2f} | {da} | {b:.2f} | {db} |")
    out.append("")
    window = read(folder, "window11/camera_intrinsics.txt")
    wrms = re.search(r"reprojection rms ([0-9.]+) px over (\d+) views", window)
    wfx = re.search(r"^  fx = ([-0-9.]+)", window, re.M).group(1)
    wcy = re.search(r"^  cy = ([-0-9.]+)", window, re.M).group(1)
    bad = {k: v for k, v in view_rms(window).items() if v > 1.0}
    mine = view_rms(text)
    out.append("### Why a new user's calibration of these frames is off\n")
    out.append("OpenCV's `findChessboardCorners` followed by `cornerSubPix` with the usual fixed "
               "11 px half-window (a 23 x 23 px window) is what tutorials do. On these frames it "
               f"gives a reprojection rms of {wrms.group(1)} px over {wrms.group(2)} views, fx "
               f"{wfx} and cy {wcy} (`window11/camera_intrinsics.txt`: `camera-intrinsics "
               "--corner-window 11`), because "
               f"{len(bad)} views reproject more than 1 px off: " +
               ", ".join(f"{k} ({v:.2f} px; {mine.get(k, float('nan')):.2f} px with ours)" for k, v in sorted(bad.items())) +
               ". These are the far and strongly turned boards, whose corners are 8-21 px apart "
               "in the image: a window wider than the spacing spans the neighbouring corners, and "
               "cornerSubPix pulls corners onto their neighbours. "
               "`camera-intrinsics` refines each board in a half-window of half its smallest "
               "corner spacing (2-11 px; vision/board_detection.cc), and the sector-based detector "
               "where the classic one finds nothing (frame 37); then every view is kept and none "
               "needs leaving out.\n")
    return out


def noise_section(folder):
    rows = list(csv.DictReader(open(os.path.join(folder, "board_noise.csv"))))
    out = ["## The real depth's random error on the board\n",
           "`scripts/kinect_herrera_noise.py` (`board_noise.csv`): per board frame the robust sigma "
           "(1.4826 MAD) of the depth about the RANSAC plane in the toolbox's polygon, every pixel "
           "of the polygon along its undistorted ray (the depth already through the toolbox's "
           "distortion map), against Khoshelham & Oude Elberink's sigma_z = 1.425e-3 z^2 at the "
           "polygon's median depth z; and the share of the polygon's pixels without a reading.\n",
           "| frame | z (m) | view (deg) | sigma (mm) | 1.425e-3 z^2 (mm) | ratio | holes |",
           "|---|---|---|---|---|---|---|"]
    for r in rows:
        out.append(f"| {r['id']} | {r['z_m']} | {r['view_deg']} | {r['sigma_mm']} | "
                   f"{r['khoshelham_sigma_mm']} | {r['ratio']} | {100 * float(r['holes_share']):.2f} % |")
    facing = [float(r["ratio"]) for r in rows if float(r["view_deg"]) < 15 and float(r["z_m"]) >= 0.9]
    facing.sort()
    median = facing[len(facing) // 2]
    out.append("")
    out.append(f"On the boards that face the camera (view under 15 deg) from 0.9 m on, the real "
               f"sigma is {facing[0]:.2f}-{facing[-1]:.2f} times Khoshelham's (median {median:.2f}): "
               "outside the +-25 % that the simulated Kinect, anchored on Khoshelham, is checked "
               "to in `results/sensors/`. Turned boards and the nearest frames are higher still. The "
               "holes on the nearest frames are mostly the raw frame's 8 rightmost columns, which "
               "never hold a reading, inside polygons drawn to the image's edge.\n")
    return out


def main():
    folder, data = sys.argv[1], sys.argv[2]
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
    out += noise_section(folder)
    out += intrinsics_section(folder, data)
    out.append("## Not here yet\n")
    out.append("camera_from_depth and the depth unit calibrated against the colour camera "
               "(`lkcalib rig` on these planes-only files), the fixed pattern measured on the "
               "wall frames against the toolbox's map, the simulated Kinect with this unit's "
               "distortion and its noise set from the measurement above: the open parts of the "
               "real-Kinect issue. The planes-only correspondences both cameras need are here "
               "(`search_planes.yaml`, `polygon_planes.yaml`; `extract --camera color` on the "
               "same import gives the colour planes).\n")
    print("\n".join(out))


if __name__ == "__main__":
    main()
