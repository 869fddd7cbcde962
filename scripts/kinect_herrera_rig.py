#!/usr/bin/python3
"""rig.csv: each `lkcalib rig` of scripts/kinect_herrera against the toolbox's two results.

Per rig: the poses it kept and left out, its variance factor, its camera_from_depth against
full_set.yml's and small_set.yml's dR, dt (rotation angle of R R_toolbox^T, |t - t_toolbox|),
the chi2 of the toolbox's link against it (the given link the rig tested, full_set's), the unit's
focal scale and disparity offset with 1-sigma, and the corrected unit's depth against the
toolbox's z = 1 / (dc[1] d_k + dc[0]) for the same corrected disparity: the largest |z / z_toolbox
- 1| over the depths of the board frames (0-37) in that rig's depth planes.

Usage: kinect_herrera_rig.py OUT_FOLDER DATA_FOLDER WORK_FOLDER  (prints the CSV)
"""
import csv
import math
import os
import sys

import numpy as np
import yaml

from kinect_herrera_toolbox import toolbox_matrix

RIGS = [  # name, depth planes, colour planes, what
    ("map", "polygon_planes.yaml", "color_planes.yaml"),
    ("map_small", "polygon_planes.yaml", "color_planes.yaml"),
    ("map_free", "polygon_planes.yaml", "color_planes.yaml"),
    ("map_none", "polygon_planes.yaml", "color_planes.yaml"),
    ("map_toolbox_color", "polygon_planes.yaml", "color_planes_toolbox.yaml"),
    ("no_map", "polygon_planes_no_map.yaml", "color_planes.yaml"),
    ("nominal", "polygon_planes_nominal.yaml", "color_planes.yaml"),
]


def angle_deg(a, b):
    c = (np.trace(a @ b.T) - 1.0) / 2.0
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))


def main():
    out, data, work = sys.argv[1:4]
    toolbox = {}
    for name in ("full_set", "small_set"):
        path = os.path.join(data, name + ".yml")
        # dR as lkcalib reads it: the nearest rotation to the file's 6-decimal matrix.
        u, _, vt = np.linalg.svd(np.array(toolbox_matrix(path, "dR")).reshape(3, 3))
        toolbox[name] = (u @ vt, np.array(toolbox_matrix(path, "dt")),
                         np.array(toolbox_matrix(path, "dc")))
    c0_t, c1_t = toolbox["full_set"][2]
    writer = csv.writer(sys.stdout, lineterminator="\n")
    writer.writerow(["rig", "depth_planes", "color_planes", "unit_model", "poses", "left_out",
                     "variance_factor", "full_set_deg", "full_set_mm", "small_set_deg",
                     "small_set_mm", "given_chi2", "given_p", "focal_scale", "focal_scale_sd",
                     "disparity_offset_px", "inverse_depth_offset_sd_per_m",
                     "unit_depth_max_diff_percent", "board_depths_m"])
    for name, depth_file, color_file in RIGS:
        rig = yaml.safe_load(open(os.path.join(out, "rig", name + ".yaml")))
        link = rig["camera_from_depth"]
        r = np.array(link["R"]).reshape(3, 3)
        t = np.array(link["t"])
        row = [name, depth_file, color_file, rig["unit_model"], rig["poses"]["both"],
               " ".join(str(p["id"]) for p in rig["rejected"]),
               f"{rig['weighting']['variance_factor']:.1f}"]
        for key in ("full_set", "small_set"):
            row += [f"{angle_deg(r, toolbox[key][0]):.3f}",
                    f"{1e3 * np.linalg.norm(t - toolbox[key][1]):.1f}"]
        given = rig["given"][0]["against_its_data"]
        row += [f"{given['chi2']:.1f}", f"{given['p']:.2g}"]
        c = rig["depth_unit_correction"]
        sd = rig["std_dev"]
        row += [f"{c['focal_scale']:.5f}", f"{sd[6]:.5f}",
                f"{c['rt_depth']['disparity_offset_px']:.3f}" if "rt_depth" in c else "",
                f"{sd[8]:.5f}"]
        unit = yaml.safe_load(open(os.path.join(work, "rig_" + name + "_unit.yaml")))
        c0, c1 = unit["disparity"]["c0"], unit["disparity"]["c1"]
        planes = yaml.safe_load(open(os.path.join(out, depth_file)))["poses"]
        depths = [p["plane"]["distance"] for p in planes if p["id"] <= 37]
        z = np.linspace(min(depths), max(depths), 400)
        d = (1.0 / z - c0_t) / c1_t  # the toolbox's corrected disparity of depth z
        ours = 1.0 / (c1 * d + c0)
        row += [f"{100 * np.max(np.abs(ours / z - 1.0)):.2f}",
                f"{min(depths):.2f}-{max(depths):.2f}"]
        writer.writerow(row)


if __name__ == "__main__":
    main()
