#!/usr/bin/python3
"""The real Kinect's depth on its board frames, against Khoshelham & Oude Elberink (2012).

Usage: kinect_herrera_noise.py DATASET POLYGON_PLANES.yaml FIRST LAST OUT.csv
DATASET is `lkcalib import --kinect-toolbox --roi-polygons` output (each pose's polygon its
ROI, the depth through the toolbox's unit); POLYGON_PLANES.yaml is `lkcalib extract`'s
planes-only correspondences on it (the RANSAC plane in each polygon). Per board frame in
[FIRST, LAST] writes: id, the median depth z of the polygon's pixels (m), the robust sigma of
the depth residuals about the plane (1.4826 MAD of z - z_plane along each pixel's undistorted
ray, the IR lens of the dataset's depth stream; all pixels, not only RANSAC's inliers, mm),
Khoshelham's random error sigma_z = 1.425e-3 z^2 at that z (mm), their ratio, the board's
view angle (deg), and the share of the polygon's pixels without a reading (holes).
"""
import csv
import re
import sys

import numpy as np
import yaml
from matplotlib.path import Path
from PIL import Image


def undistorted_rays(stream):
    """(x, y) of every pixel through the inverse of Brown-Conrady (fixed-point iteration)."""
    v, u = np.mgrid[0:stream["height"], 0:stream["width"]].astype(float)
    xd = (u - stream["cx"]) / stream["fx"]
    yd = (v - stream["cy"]) / stream["fy"]
    k1, k2, p1, p2, k3 = stream.get("coefficients", [0, 0, 0, 0, 0])
    x, y = xd.copy(), yd.copy()
    for _ in range(20):
        r2 = x * x + y * y
        radial = 1 + k1 * r2 + k2 * r2 * r2 + k3 * r2 ** 3
        dx = 2 * p1 * x * y + p2 * (r2 + 2 * x * x)
        dy = p1 * (r2 + 2 * y * y) + 2 * p2 * x * y
        x, y = (xd - dx) / radial, (yd - dy) / radial
    return x, y


def main():
    dataset, planes_file, first, last, out = (sys.argv[1], sys.argv[2], int(sys.argv[3]),
                                              int(sys.argv[4]), sys.argv[5])
    planes = {p["id"]: p["plane"] for p in yaml.safe_load(open(planes_file))["poses"]}
    manifest = yaml.safe_load(open(dataset + "/dataset.yaml"))
    stream = manifest["streams"]["depth"]
    x, y = undistorted_rays(stream)
    v, u = np.mgrid[0:480, 0:640]
    pixels = np.c_[u.ravel(), v.ravel()]
    rows = []
    for pose in manifest["poses"]:
        pid = pose["id"]
        if pid < first or pid > last or pid not in planes or "roi" not in pose:
            continue
        inside = Path(pose["roi"]["polygon"]).contains_points(pixels).reshape(480, 640)
        raw = np.array(Image.open(dataset + "/" + pose["raw"]["depth"]))
        depth = np.array(Image.open(dataset + "/" + pose["files"]["depth"])).astype(float) * stream["depth_scale"]
        holes = float(np.mean(raw[inside] >= 2047))
        valid = inside & (depth > 0)
        n = np.array(planes[pid]["normal"])
        d = planes[pid]["distance"]
        along = n[0] * x[valid] + n[1] * y[valid] + n[2]
        z_plane = d / along
        residual = depth[valid] - z_plane
        sigma = 1.4826 * np.median(np.abs(residual - np.median(residual)))
        z = float(np.median(depth[valid]))
        khoshelham = 1.425e-3 * z * z
        centroid = np.array([np.median(x[valid] * depth[valid]), np.median(y[valid] * depth[valid]), z])
        view = np.degrees(np.arccos(abs(n @ centroid) / np.linalg.norm(centroid)))
        rows.append([pid, f"{z:.3f}", f"{1000 * sigma:.2f}", f"{1000 * khoshelham:.2f}",
                     f"{sigma / khoshelham:.2f}", f"{view:.0f}", f"{holes:.4f}"])
    with open(out, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["id", "z_m", "sigma_mm", "khoshelham_sigma_mm", "ratio", "view_deg",
                         "holes_share"])
        writer.writerows(rows)


if __name__ == "__main__":
    main()
