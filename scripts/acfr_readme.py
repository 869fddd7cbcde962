#!/usr/bin/python3
"""Writes the README of results/real/acfr_2d_lidar_camera/ from the files scripts/acfr made
(every number below is read from them). Usage: acfr_readme.py RESULTS_DIR > README.md"""
import csv
import math
import os
import sys

import yaml

DEG = 180.0 / math.pi


def components(path):
    return yaml.safe_load(open(path))["prior"]


def fmt(name, c):
    rotation = name.startswith("r")
    scale, unit, digits = (DEG, "deg", 3) if rotation else (1000.0, "mm", 1)
    return "%+.*f ± %.*f %s" % (digits, c["estimate"] * scale, digits, c["posterior_sigma"] * scale, unit)


def main(folder):
    tight = components(os.path.join(folder, "calibration.yaml"))
    loose = components(os.path.join(folder, "loose_prior", "calibration.yaml"))
    extract = open(os.path.join(folder, "extract.txt")).read().strip()
    refusal = open(os.path.join(folder, "refusal.txt")).read().strip().splitlines()
    squares = list(csv.DictReader(open(os.path.join(folder, "square_size.csv"))))
    best = min(squares, key=lambda row: float(row["laser_residual_sigma_mm"]))
    names = ["rx", "ry", "rz", "tx", "ty", "tz"]
    meaning = {"rx": "pitch of the scan plane (about the camera's x)",
               "ry": "yaw (about the camera's vertical y)",
               "rz": "roll of the scan plane (about the camera's optical axis z)",
               "tx": "lateral offset (camera x, right)", "ty": "height (camera y, down)",
               "tz": "forward offset (camera z)"}
    out = []
    w = out.append
    w("# The ACFR camera + 2-D lidar capture, calibrated as a new user would\n")
    w("Written by `scripts/acfr` (run by `scripts/reproduce` when `../shared/data/real/` is "
      "there) from the real capture `acfr_2d_lidar_camera` (ACFR-RPG/camera_2d_lidar_calibration, "
      "`examples/`): 5 colour images of a chessboard on a white panel and 5 scans of a 360° "
      "lidar. The inputs are read from `../shared`, never copied here; every number below is "
      "read from the files beside this page by `scripts/acfr_readme.py`.\n")
    w("```\nlkcalib import --pcd DATA/lasers --color-images DATA/images \\\n"
      "  --color-intrinsics experiments/real/acfr_2d_lidar_camera/camera_info.yaml --out DATASET\n"
      "lkcalib extract --dataset DATASET --camera color \\\n"
      "  --target experiments/real/acfr_2d_lidar_camera/target.yaml --out correspondences.yaml\n"
      "lkcalib calibrate --correspondences correspondences.yaml            # refuses, exit 2\n"
      "lkcalib calibrate --correspondences correspondences.yaml \\\n"
      "  --prior experiments/real/acfr_2d_lidar_camera/prior.yaml --output calibration.yaml\n"
      "lkcalib overlay --dataset DATASET --calibration calibration.yaml \\\n"
      "  --correspondences correspondences.yaml --out overlay\n```\n")
    w("The intrinsics are the original authors' (their README); the target file is ours "
      "(11 × 8 inner corners).\n")
    w("## The boards (`extract.txt`)\n")
    w("```\n" + extract + "\n```\n")
    w("## Our own intrinsics from these views (`camera_intrinsics.txt`)\n")
    w("`lkcalib camera-intrinsics` on the same five images, for comparison only (the authors' "
      "intrinsics, from their own calibration capture, are the ones used above). Its warnings "
      "say why these five views are not enough:\n")
    w("```\n" + open(os.path.join(folder, "camera_intrinsics.txt")).read().strip() + "\n```\n")
    w("## Without a prior (`refusal.txt`)\n")
    w("The board only turns about the vertical and the scan plane is horizontal, so the plane "
      "normals do not span 3-D. `calibrate` says so and exits 2:\n")
    w("```\n" + "\n".join(refusal) + "\n```\n")
    w("## With the prior (`calibration.yaml`, `calibrate.txt`)\n")
    w("`prior.yaml` says what a user of the rig would know without the data: both sensors "
      "level to 0.5° and facing the same way, the lidar's height within 10 cm of the camera's "
      "(not documented: an assumption, not a measurement), the horizontal offsets and the "
      "yaw free. `loose_prior/` is the same with 2° on roll and pitch. Rotations are about the "
      "prior's nominal (laser x = camera z, laser y = −camera x); the camera's optical frame.\n")
    w("| component | prior 0.5° (shipped) | from | prior 2° | from | moved by |")
    w("|---|---|---|---|---|---|")
    for name in names:
        a, b = tight["components"][name], loose["components"][name]
        shift = abs(a["estimate"] - b["estimate"]) * (DEG if name.startswith("r") else 1000.0)
        w("| %s %s | %s | %s | %s | %s | %.*f %s |" % (
            name, meaning[name], fmt(name, a), a["from"], fmt(name, b), b["from"],
            3 if name.startswith("r") else 1, shift, "deg" if name.startswith("r") else "mm"))
    w("")
    w("Laser residual σ %.2f mm (%.2f with the looser prior); the data determine %.2f (%.2f) of "
      "the 6 parameters.\n" % (1000 * tight["laser_residual_sigma"], 1000 * loose["laser_residual_sigma"],
                               tight["data_parameters"], loose["data_parameters"]))
    w("## How far to trust it\n")
    stable = []
    for name in names:
        a, b = tight["components"][name], loose["components"][name]
        both_data = a["from"] == "data" and b["from"] == "data"
        apart = abs(a["estimate"] - b["estimate"])
        sigma = max(a["posterior_sigma"], b["posterior_sigma"])
        # Negligible: 1 mm, 0.05 deg; else within the larger posterior sigma.
        floor = 0.05 / DEG if name.startswith("r") else 0.001
        if both_data and apart <= max(sigma, floor):
            stable.append(name)
    w("- **From the data, whichever prior:** %s (%s): their posterior σ is what the five poses "
      "give, and the two priors move them by less than one σ (or 1 mm, 0.05°). These are the numbers to use." %
      (", ".join(stable), "; ".join(meaning[n] for n in stable)))
    others = [n for n in names if n not in stable]
    worst = max(others, key=lambda n: abs(loose["components"][n]["estimate"] -
                                          loose["components"][n]["nominal"]) /
                loose["components"][n]["prior_sigma"]) if others else None
    w("- **As good as the prior:** %s. The normals spread only a degree or so about the "
      "vertical, so the poses hardly see these; with a loose prior the fit uses that little "
      "spread and lands where systematic errors put it: with 2° on roll and pitch, %s ends at "
      "%s, which `loose_prior/calibrate.txt` flags when it is past 3 prior σ. Measure the "
      "height and level the mount, or capture poses with the board tilted forward and back."
      % (", ".join(others), worst, fmt(worst, loose["components"][worst])))
    # The residual's minimum over the square size: a parabola through the three lowest.
    ordered = sorted(squares, key=lambda row: float(row["square_m"]))
    k = ordered.index(best)
    k = min(max(k, 1), len(ordered) - 2)
    (x0, y0), (x1, y1), (x2, y2) = [(float(r["square_m"]), float(r["laser_residual_sigma_mm"]))
                                    for r in ordered[k - 1:k + 2]]
    denominator = (x0 - x1) * (x0 - x2) * (x1 - x2)
    a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / denominator
    b = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / denominator
    minimum = -b / (2 * a)
    at = {float(r["square_m"]): r for r in squares}
    slope = (float(at[0.0195]["tz_mm"]) - float(at[0.0185]["tz_mm"])) / 1.0  # mm a mm of square
    w("- **The board's scale sets the forward offset.** The capture does not document its "
      "square; the PDF prints 20 mm squares at 100 %%, its README guesses 19 mm. The laser "
      "decides (`square_size.csv`): the residual σ is %s mm at 0.019 m against %s mm at 0.020 m, "
      "and smallest near %.4f m (a parabola through the three lowest). `target.yaml` keeps the "
      "documented 0.019 m. A board scale error moves the planes' distances, and tz with them: "
      "%.0f mm of tz a millimetre of square, so tz is known to the board's scale, not to its "
      "%.1f mm σ; tx and the yaw move by %s mm and %s° over the same millimetre.\n" % (
          at[0.019]["laser_residual_sigma_mm"], at[0.02]["laser_residual_sigma_mm"], minimum,
          slope, 1000 * tight["components"]["tz"]["posterior_sigma"],
          "%.1f" % abs(float(at[0.0195]["tx_mm"]) - float(at[0.0185]["tx_mm"])),
          "%.2f" % abs(float(at[0.0195]["ry_deg"]) - float(at[0.0185]["ry_deg"]))))
    w("| square (m) | laser residual σ (mm) | tx (mm) | tz (mm) | ry (deg) |")
    w("|---|---|---|---|---|")
    for row in squares:
        w("| %s | %s | %s | %s | %s |" % (row["square_m"], row["laser_residual_sigma_mm"],
                                         row["tx_mm"], row["tz_mm"], row["ry_deg"]))
    w("")
    w("## Overlays (`overlay/`, `lkcalib overlay`)\n")
    w("Every laser point drawn into its image by the calibration: green within 1 cm of the "
      "board plane, yellow to red up to 5 cm, blue dots beyond (the room). The green run must "
      "cover the panel's width exactly and lie level across it.\n")
    for name in sorted(os.listdir(os.path.join(folder, "overlay"))):
        w("![pose %s](overlay/%s)" % (name[:3], name))
    w("")
    print("\n".join(out))


if __name__ == "__main__":
    main(sys.argv[1])
