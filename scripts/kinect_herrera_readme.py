#!/usr/bin/python3
"""results/real/kinect_herrera/README.md from the files scripts/kinect_herrera wrote.

Usage: kinect_herrera_readme.py OUT_FOLDER DATA_FOLDER  (prints the README)
"""
import csv
import math
import os
import re
import sys

from kinect_herrera_toolbox import against_toolbox_link, toolbox_matrix


def read(folder, name):
    with open(os.path.join(folder, name)) as f:
        return f.read()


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


def plane_file(folder, name):
    """Per pose id: (normal, distance) of a correspondence file (its plane lines)."""
    planes = {}
    pose = None
    for line in read(folder, name).splitlines():
        m = re.match(r"  - id: (\d+)", line)
        if m:
            pose = int(m.group(1))
        m = re.match(r"    plane: \{normal: \[([^\]]*)\], distance: ([-0-9.e]+)\}", line)
        if m and pose is not None:
            planes[pose] = ([float(x) for x in m.group(1).split(",")], float(m.group(2)))
    return planes


def rig_pose_checks(folder, name):
    """Per pose id of rig/NAME.yaml: (angle_deg, distance_mm, z, kept)."""
    checks = {}
    kept = True
    for line in read(folder, os.path.join("rig", name + ".yaml")).splitlines():
        if line.startswith("rejected:"):
            kept = False
        if line.startswith("pose_checks:"):
            kept = True
        m = re.match(r"  - \{id: (\d+), angle_deg: ([-0-9.e]+), distance_mm: ([-0-9.e]+), z: ([-0-9.e]+)",
                     line)
        if m:
            checks[int(m.group(1))] = (float(m.group(2)), float(m.group(3)), float(m.group(4)), kept)
    return checks


def rig_section(folder, data):
    rigs = {r["rig"]: r for r in csv.DictReader(open(os.path.join(folder, "rig.csv")))}
    what = {
        "map": "the toolbox's unit with its map; our colour intrinsics; rt-depth's s and offset",
        "map_free": "the same; s, disparity scale and offset free",
        "map_none": "the same; the unit as it is (camera_from_depth alone)",
        "map_toolbox_color": "the toolbox's unit with its map; the toolbox's colour intrinsics rK1",
        "no_map": "the toolbox's unit without its map; our colour intrinsics",
        "nominal": "the nominal Kinect (fx 575.8, no lens model, no map); free unit",
    }
    out = ["## camera_from_depth and the depth unit against the colour camera\n",
           "`lkcalib rig` on planes only (no laser): the colour camera's board planes (PnP, "
           "`color_planes.yaml`) are metric, so paired with the depth camera's (`polygon_planes*.yaml`, "
           "RANSAC inside the toolbox's polygons) they give camera_from_depth and the depth unit's "
           "correction together, each pose weighted by its two planes' covariance times one "
           "variance factor that the pairs estimate, a pose whose planes disagree with the fit of "
           "the others left out (F test at 1 % over the poses). Each run tests the toolbox's "
           "`dR`, `dt` as a given link with its stated `err_*` (`rig/NAME.txt`); `rig.csv` "
           "compares each with both toolbox results (written by `scripts/kinect_herrera_rig.py`).\n",
           "| rig | what | poses kept (left out) | variance factor | vs full_set (deg, mm) | "
           "vs small_set (deg, mm) | focal scale (1-sigma) | disparity offset (px) | unit depth vs "
           "the toolbox's, largest |diff| |",
           "|---|---|---|---|---|---|---|---|---|"]
    for name in ("map", "map_free", "map_none", "map_toolbox_color", "no_map", "nominal"):
        r = rigs[name]
        unit = "" if r["unit_model"] == "none" else f"{r['focal_scale']} ({r['focal_scale_sd']})"
        offset = "" if r["unit_model"] == "none" else r["disparity_offset_px"]
        depth = "" if r["unit_model"] == "none" else r["unit_depth_max_diff_percent"] + " %"
        out.append(f"| {name} | {what[name]} | {r['poses']} ({r['left_out'] or 'none'}) | "
                   f"{r['variance_factor']} | {r['full_set_deg']}, {r['full_set_mm']} | "
                   f"{r['small_set_deg']}, {r['small_set_mm']} | {unit} | {offset} | {depth} |")
    main = rigs["map"]
    dr_full = toolbox_matrix(os.path.join(data, "full_set.yml"), "dR")
    dr_small = toolbox_matrix(os.path.join(data, "small_set.yml"), "dR")
    trace = sum(dr_full[3 * i + k] * dr_small[3 * i + k] for i in range(3) for k in range(3))
    toolbox_deg = math.degrees(math.acos(max(-1.0, min(1.0, (trace - 1) / 2))))
    toolbox_mm = 1e3 * math.dist(toolbox_matrix(os.path.join(data, "full_set.yml"), "dt"),
                                 toolbox_matrix(os.path.join(data, "small_set.yml"), "dt"))
    factors = [float(r["variance_factor"]) for r in rigs.values()]
    sigma = re.search(r"1-sigma ([0-9.]+) deg, ([0-9.]+) mm", read(folder, "rig/map.txt"))
    out.append("")
    out.append(f"**camera_from_depth: {main['full_set_deg']} deg / {main['full_set_mm']} mm from "
               f"full_set.yml and {main['small_set_deg']} deg / {main['small_set_mm']} mm from "
               f"small_set.yml (the two differ by {toolbox_deg:.2f} deg and {toolbox_mm:.1f} mm); "
               f"the calibrated unit's depth within {main['unit_depth_max_diff_percent']} % of the "
               "toolbox's z = 1 / (dc[1] d_k + dc[0]) over the board frames' depths "
               f"({main['board_depths_m']} m)** (rig `map`). The unit's depth is compared for the "
               "same corrected disparity d_k; the rigs without the map (`no_map`, `nominal`) fold "
               "the map's mean into their line, so their line differs from the toolbox's (which "
               "has the map beside it) most at the far end. `nominal` starts from nothing of the "
               "toolbox's: its focal scale finds the IR camera's focal length "
               f"({float(rigs['nominal']['focal_scale']) * 575.8157:.1f} px against the toolbox's "
               f"dK {toolbox_matrix(os.path.join(data, 'full_set.yml'), 'dK')[0]:.1f}), but its "
               "principal point and lens are the nominal ones, which turns camera_from_depth.\n")
    out.append(f"The toolbox's link is outside our stated uncertainty (chi2 {main['given_chi2']} "
               "on 6 against full_set.yml): the variance factors say the planes' own covariances "
               f"are {math.sqrt(min(factors)):.0f}-{math.sqrt(max(factors)):.0f} times too small in "
               "sigma (a Kinect's noise is correlated over its correlation window, the fit counts "
               f"its pixels as independent); after them our 1-sigma is {sigma.group(1)} deg and "
               f"{sigma.group(2)} mm, smaller than the two toolbox results' difference from each "
               "other. Which data support which, pose by pose, at the rig `map` (ours) and at the "
               "toolbox's own calibration (`dR`, `dt` of full_set.yml, the colour planes with its "
               "rK1), with and without its map:\n")
    checks = rig_pose_checks(folder, "map")
    color = plane_file(folder, "color_planes_toolbox.yaml")
    depth = plane_file(folder, "polygon_planes.yaml")
    no_map = plane_file(folder, "polygon_planes_no_map.yaml")
    dr = dr_full
    dt = toolbox_matrix(os.path.join(data, "full_set.yml"), "dt")

    def at_toolbox(pose, planes):
        return against_toolbox_link(color[pose], planes[pose], dr, dt)

    out.append("| frame | depth plane d (m) | ours: angle (deg), distance (mm), z | toolbox: angle "
               "(deg), distance (mm) | toolbox without its map |")
    out.append("|---|---|---|---|---|")
    far = {"map": [], "no_map": []}
    for pose in sorted(color):
        if pose not in depth:
            continue
        angle, distance = at_toolbox(pose, depth)
        angle_no_map, distance_no_map = at_toolbox(pose, no_map)
        if abs(distance) > 10.0:
            far["map"].append(pose)
        if abs(distance_no_map) > 10.0:
            far["no_map"].append(pose)
        c = checks.get(pose)
        ours = "" if c is None else (f"{c[0]:.2f}, {c[1]:+.1f}, {c[2]:.1f}" +
                                     ("" if c[3] else " (left out)"))
        out.append(f"| {pose} | {depth[pose][1]:.3f} | {ours} | {angle:.2f}, {distance:+.1f} | "
                   f"{angle_no_map:.2f}, {distance_no_map:+.1f} |")
    out.append("")
    near = [p for p in sorted(color) if p in depth and p not in far["map"]]
    out.append("At the toolbox's own calibration, " + str(len(near)) + " frames agree with their "
               "colour planes within 10 mm at depths up to 3.4 m, while frames " +
               ", ".join(str(p) for p in far["map"]) + " are further apart (without the map: " +
               ", ".join(str(p) for p in far["no_map"]) + "), by up to " +
               f"{max(abs(at_toolbox(p, depth)[1]) for p in far['map']):.0f} mm, and with opposite "
               "signs in frames at the same depth (23-25 against 34-37): no depth unit, ours or the "
               "toolbox's, makes a depth error that changes sign between frames at the same depth. "
               "These frames' depth and colour do not show the board at the same place. The data "
               "support leaving them out, which our rig does for the worst of them by its test, not "
               "by hand, and no unit correction is tuned to them.\n")
    return out


def pattern_section(folder):
    rows = list(csv.reader(open(os.path.join(folder, "wall_pattern.csv"))))
    frames = rows[1:rows.index([])]
    summary = dict(zip(rows[-2], rows[-1]))
    lattice = list(csv.DictReader(open(os.path.join(folder, "wall_pattern_lattice.csv"))))
    out = ["## The fixed pattern on the wall frames\n",
           "`scripts/kinect_herrera_pattern.py` on frames 38-45 (a wall, facing, "
           f"{frames[0][1]}-{frames[-1][1]} m): each wall's plane fitted through the toolbox's "
           "unit *without* its map (`polygon_planes_no_map.yaml`), each pixel's residual in raw "
           "disparity units (the raw value the plane predicts less the one read), against the "
           "toolbox's own correction beta(u, v) exp(alpha0 - alpha1 d) of that pixel "
           "(`wall_pattern.csv`):\n",
           "| frame | depth (m) | residual rms (raw units) | toolbox's correction rms | "
           "correlation |", "|---|---|---|---|---|"]
    for r in frames:
        out.append(f"| {r[0]} | {r[1]} | {r[2]} | {r[3]} | {r[4]} |")
    out.append("")
    out.append(f"The per-pixel mean of the frames' residuals over their decay (the measured "
               f"beta, {int(summary['mean_pattern_pixels'])} pixels read in at least half the "
               f"frames and fitted by the toolbox) correlates **{summary['correlation_with_beta']}** "
               f"with the toolbox's `dc_beta` ({summary['correlation_without_planes']} with each "
               "one's best plane in (u, v) taken out, which the wall's fit absorbs); its rms is "
               f"{summary['measured_rms_raw']} raw units against the map's "
               f"{summary['beta_rms_raw']}. The pattern is the unit's, fixed, and the toolbox's map "
               "is it: the map is worth applying (it is, through `--depth-unit`).\n")
    out.append("The disparity lattice (`wall_pattern_lattice.csv`): the raw values are integers (1/8 of a "
               "pixel of disparity); on each wall every integer between the lowest and highest "
               "value read occurs (share of the range: " +
               ", ".join(sorted({r["share_of_range"] for r in lattice})) + "), and one raw step is "
               f"{lattice[0]['one_raw_step_mm']} mm of depth at {lattice[0]['z_m']} m, "
               f"{lattice[-1]['one_raw_step_mm']} mm at {lattice[-1]['z_m']} m (z^2 |c1|).\n")
    return out


def fidelity_section(folder):
    """The simulated Kinect's sigma (results/sensors/sensor_fidelity.csv, its `kinect` rows) at
    each board frame's depth and view angle class, against the real frame's."""
    path = os.path.join(os.path.dirname(os.path.dirname(folder.rstrip("/"))), "sensors",
                        "sensor_fidelity.csv")
    model = {}
    for r in csv.DictReader(open(path)):
        if r["sensor"] != "kinect" or r["property"] not in ("depth_sigma_facing", "depth_sigma"):
            continue
        m = re.match(r"(wall|plane) ([0-9.]+) deg, z ([0-9.]+) m", r["condition"])
        if m and (m.group(1) == "plane" or r["property"] == "depth_sigma_facing"):
            model.setdefault(float(m.group(2)), []).append((float(m.group(3)), float(r["model"])))
    for key in model:
        model[key].sort()
    out = ["## The simulated Kinect against the real one\n",
           "The simulated Kinect's depth sigma (`results/sensors/sensor_fidelity.csv`, the "
           "`kinect` rows: a plane facing the camera, at 30 and at 45 deg, 1.4826 MAD or std about "
           "the plane) at each board frame's depth, interpolated, against the real frame's "
           "(`board_noise.csv`); the real boards turned 48-61 deg are set against the simulated "
           "45 deg plane, the nearest it has. Outside 0.85-3.9 m the simulation has no row.\n",
           "| frame | z (m) | view (deg) | real sigma (mm) | simulated (mm) | simulated / real |",
           "|---|---|---|---|---|---|"]
    outside = []
    count = 0
    khoshelham = [float(r["ratio"]) for r in csv.DictReader(open(os.path.join(folder, "board_noise.csv")))
                  if float(r["z_m"]) >= 1.0]
    for r in csv.DictReader(open(os.path.join(folder, "board_noise.csv"))):
        z, view = float(r["z_m"]), float(r["view_deg"])
        angle = min(model, key=lambda a: abs(a - view))
        points = model[angle]
        if not points[0][0] <= z <= points[-1][0]:
            continue
        for (z0, s0), (z1, s1) in zip(points, points[1:]):
            if z0 <= z <= z1:
                sim = 1e3 * (s0 + (s1 - s0) * (z - z0) / (z1 - z0))
        ratio = sim / float(r["sigma_mm"])
        count += 1
        if abs(ratio - 1.0) > 0.25:
            outside.append(r["id"])
        out.append(f"| {r['id']} | {z:.2f} | {view:.0f} (as {angle:.0f}) | {r['sigma_mm']} | "
                   f"{sim:.2f} | {ratio:.2f} |")
    out.append("")
    out.append(f"**{len(outside)} of {count} frames** have the simulated sigma outside +-25 % of "
               "the real one (" + ", ".join(outside) + "). By the issue's rule the simulated "
               "Kinect's random error is then wrong for this unit: it is anchored on Khoshelham & "
               "Oude Elberink's 1.425e-3 z^2, and this unit is "
               f"{min(khoshelham):.2f}-{max(khoshelham):.2f} times that beyond 1 m "
               "(`board_noise.csv`). The change (the noise set from a real unit's measurement, with "
               "this data as its source, and every simulated result regenerated) is not made yet.\n")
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
    # The colour camera's board plane (PnP with the toolbox's rK1) carried into the depth frame by
    # the toolbox's link dR, dt: a third opinion on each frame's plane.
    color = plane_file(folder, "color_planes_toolbox.yaml")
    searched = plane_file(folder, "search_planes.yaml")
    polygon = plane_file(folder, "polygon_planes.yaml")
    dr = toolbox_matrix(os.path.join(data, "full_set.yml"), "dR")
    dt = toolbox_matrix(os.path.join(data, "full_set.yml"), "dt")

    def against_color(pose, planes):
        """(deg, mm), None without both planes."""
        if pose not in color or pose not in planes:
            return None
        return against_toolbox_link(color[pose], planes[pose], dr, dt)

    def shown(difference):
        return "" if difference is None else f"{difference[0]:.2f}, {difference[1]:+.0f}"

    def as_shown(difference):
        """The difference at the table's precision (0.01 deg, 1 mm), which the summary judges."""
        return round(difference[0], 2), round(difference[1])

    out.append("| frame | found | angle to the polygon's plane (deg) | distance (mm) | polygon plane: d (m), inliers (%), rms (mm) | colour camera's plane (PnP, the toolbox's link) against the polygon's / the searched: deg, mm |")
    out.append("|---|---|---|---|---|---|")
    for r in rows:
        p = plane_line.get(r["id"], ("", "", ""))
        pose = int(r["id"])
        third = f"{shown(against_color(pose, polygon))} / {shown(against_color(pose, searched))}"
        if r["found"] == "1":
            out.append(f"| {r['id']} | yes | {r['angle_deg']} | {r['distance_mm']} | {p[0]}, {p[1]}, {p[2]} | {third} |")
        else:
            out.append(f"| {r['id']} | no | | | {p[0]}, {p[1]}, {p[2]} | {third} |")

    def near_color(planes):
        near = 0
        for pose in color:
            difference = against_color(pose, planes)
            if difference is not None and pose <= 37:
                angle, mm = as_shown(difference)
                near += angle <= 2.0 and abs(mm) <= 20.0
        return near
    out.append("")
    sides = []
    for r in off:
        pose = int(r["id"])
        a, b = against_color(pose, polygon), against_color(pose, searched)
        if a is None or b is None:
            continue
        (aa, am), (ba, bm) = as_shown(a), as_shown(b)
        nearer = "the polygon's" if aa + abs(am) / 10.0 < ba + abs(bm) / 10.0 else "the searched"
        sides.append(f"{pose} ({nearer})")
    out.append(f"Against the colour camera's plane (the last column), {near_color(polygon)} of the 38 "
               f"polygon planes and {near_color(searched)} of the searched ones are within 2 deg "
               "and 2 cm. Of the frames where the search and the polygon disagree, the colour "
               "camera's plane is nearer to: " + ", ".join(sides) + " (nearer: the smaller angle "
               "plus |distance| / 10 mm per deg). Frames whose polygon plane is more than 2 deg from "
               "the colour camera's: " + ", ".join(
                   str(p) for p in sorted(color) if p <= 37 and against_color(p, polygon) is not None
                   and as_shown(against_color(p, polygon))[0] > 2.0) + ".")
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
    out += rig_section(folder, data)
    out += pattern_section(folder)
    out += fidelity_section(folder)
    out.append("## Not here yet\n")
    out.append("The simulated Kinect with this unit's distortion map and its noise set from the "
               "measurement above, the colour board as evidence in the target search: the open "
               "parts of the real-Kinect issue.\n")
    print("\n".join(out))


if __name__ == "__main__":
    main()
