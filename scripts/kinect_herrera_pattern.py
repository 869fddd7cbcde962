#!/usr/bin/python3
"""The real Kinect's fixed pattern on its wall frames, against the toolbox's distortion map.

Usage: kinect_herrera_pattern.py DATASET NO_MAP_PLANES.yaml FIRST LAST TOOLBOX.yml OUT_PREFIX
DATASET is `lkcalib import --kinect-toolbox --roi-polygons` output (the raw disparity of each
pose kept, its depth stream the toolbox's IR lens); NO_MAP_PLANES.yaml is `lkcalib extract
--depth-unit TOOLBOX.yml --no-disparity-map` on it: each wall's RANSAC plane with the unit's
line alone, nothing of its map. For each wall frame in [FIRST, LAST], each pixel's residual in
raw disparity units, r = d_plane - d with d_plane = (1 / z_plane - c0) / c1 the raw value the
plane predicts along the pixel's undistorted ray and d the raw value read: the toolbox's model
(Herrera et al., TPAMI 2012, Eq. 5) says r = beta(u, v) exp(alpha0 - alpha1 d) plus noise. Each
frame's r over its decay is an estimate of beta; their per-pixel mean over the frames (pixels
read in at least half of them) is the measured fixed pattern. Writes OUT_PREFIX.csv: per frame
its depth, the pattern's rms and the correlation of its residuals with the toolbox's
beta exp(...) over the pixels both know; and the mean pattern's correlation with beta, as it
is and with each one's best plane in (u, v) taken out (the wall's fitted plane absorbs a
pattern's planar part). OUT_PREFIX_lattice.csv: on each wall frame the raw values read, how
many distinct ones in their range, and the depth of one raw step there (z^2 |c1|).
"""
import csv
import sys

import numpy as np
import yaml
from matplotlib.path import Path
from PIL import Image

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from kinect_herrera_noise import undistorted_rays  # noqa: E402
from kinect_herrera_toolbox import toolbox_matrix  # noqa: E402


def without_plane(values, u, v):
    """values less their least-squares plane a + b u + c v."""
    a = np.c_[np.ones_like(u), u, v]
    coefficients, *_ = np.linalg.lstsq(a, values, rcond=None)
    return values - a @ coefficients


def correlation(a, b):
    a = a - a.mean()
    b = b - b.mean()
    return float(a @ b / np.sqrt((a @ a) * (b @ b)))


def main():
    dataset, planes_file, first, last, toolbox, prefix = (
        sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5], sys.argv[6])
    c0, c1 = toolbox_matrix(toolbox, "dc")
    alpha0, alpha1 = toolbox_matrix(toolbox, "dc_alpha")
    beta = np.array(toolbox_matrix(toolbox, "dc_beta")).reshape(480, 640)
    known = beta != 1.0  # the toolbox's initial value: a pixel it never fitted
    planes = {p["id"]: p["plane"] for p in yaml.safe_load(open(planes_file))["poses"]}
    manifest = yaml.safe_load(open(dataset + "/dataset.yaml"))
    x, y = undistorted_rays(manifest["streams"]["depth"])
    v, u = np.mgrid[0:480, 0:640]
    pixels = np.c_[u.ravel(), v.ravel()]
    estimates = []
    frames, lattice = [], []
    for pose in manifest["poses"]:
        pid = pose["id"]
        if pid < first or pid > last or pid not in planes:
            continue
        raw = np.array(Image.open(dataset + "/" + pose["raw"]["depth"])).astype(float)
        inside = Path(pose["roi"]["polygon"]).contains_points(pixels).reshape(480, 640)
        valid = inside & (raw < 2047)
        n = np.array(planes[pid]["normal"])
        z_plane = planes[pid]["distance"] / (n[0] * x + n[1] * y + n[2])
        residual = (1.0 / z_plane - c0) / c1 - raw
        decay = np.exp(alpha0 - alpha1 * raw)
        estimate = np.where(valid, residual / decay, np.nan)
        estimates.append(estimate)
        both = valid & known
        model = beta * decay
        z = float(np.median(planes[pid]["distance"] / (n[0] * x[valid] + n[1] * y[valid] + n[2])))
        frames.append([pid, f"{z:.3f}", f"{np.sqrt(np.mean(residual[both] ** 2)):.3f}",
                       f"{np.sqrt(np.mean(model[both] ** 2)):.3f}",
                       f"{correlation(residual[both], model[both]):.3f}"])
        values = raw[valid].astype(int)
        distinct = len(np.unique(values))
        span = int(values.max() - values.min() + 1)
        lattice.append([pid, f"{z:.3f}", int(values.min()), int(values.max()), distinct,
                        f"{distinct / span:.3f}", f"{1e3 * z * z * abs(c1):.2f}"])
    stack = np.array(estimates)
    count = np.sum(np.isfinite(stack), axis=0)
    mean = np.where(count >= (len(estimates) + 1) // 2, np.nanmean(
        np.where(np.isfinite(stack), stack, 0.0), axis=0) * len(estimates) / np.maximum(count, 1),
        np.nan)
    both = np.isfinite(mean) & known
    with open(prefix + ".csv", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["frame", "z_m", "residual_rms_raw", "toolbox_pattern_rms_raw",
                    "correlation_with_toolbox"])
        w.writerows(frames)
        w.writerow([])
        w.writerow(["mean_pattern_pixels", "correlation_with_beta",
                    "correlation_without_planes", "measured_rms_raw", "beta_rms_raw"])
        w.writerow([int(both.sum()), f"{correlation(mean[both], beta[both]):.3f}",
                    f"{correlation(without_plane(mean[both], u[both], v[both]), without_plane(beta[both], u[both], v[both])):.3f}",
                    f"{np.sqrt(np.mean((mean[both] - mean[both].mean()) ** 2)):.3f}",
                    f"{np.sqrt(np.mean((beta[both] - beta[both].mean()) ** 2)):.3f}"])
    with open(prefix + "_lattice.csv", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["frame", "z_m", "raw_min", "raw_max", "distinct_values", "share_of_range",
                    "one_raw_step_mm"])
        w.writerows(lattice)


if __name__ == "__main__":
    main()
