#!/usr/bin/python3
"""Figures of results/<experiment>/ from the files `lkcalib experiment` wrote there.

figure6.png   box plots of the absolute reprojection errors per method, metric and target
              (the paper's Figure 6 shows means and standard deviations of the same samples)
figure1_2.png the RANSAC plane's inliers over the user's ROI cloud, two views (Figures 1, 2)
figure4.png   raw laser points over their fitted line, chessboard vs modified (Figure 4)

Usage: /usr/bin/python3 scripts/plot_figures.py results/paper
Needs Debian's python3-matplotlib and python3-numpy (installed by scripts/setup).
"""
import csv
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
matplotlib.rcParams["svg.hashsalt"] = "lkcalib"
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

METADATA = {"Software": None, "Creation Time": None}  # no version or date: stable bytes


def save(fig, folder, name):
    fig.tight_layout()
    fig.savefig(os.path.join(folder, name), dpi=90, metadata=METADATA)
    plt.close(fig)


def captures(folder, suffix):
    """The figure data folder, and the sorted names of the captures with a file NAME + suffix."""
    data = os.path.join(folder, "figure_data")
    return data, sorted(n[: -len(suffix)] for n in os.listdir(data) if n.endswith(suffix))


def figure6(folder):
    samples = defaultdict(list)
    targets, methods = [], []
    with open(os.path.join(folder, "errors.csv")) as f:
        for row in csv.DictReader(f):
            key = (row["target"], row["metric"], row["method"])
            samples[key].append(100.0 * float(row["error_m"]))
            if row["target"] not in targets:
                targets.append(row["target"])
            if row["method"] not in methods:
                methods.append(row["method"])
    fig, axes = plt.subplots(len(targets), 2, figsize=(11, 3.6 * len(targets)), squeeze=False)
    for i, target in enumerate(targets):
        for j, metric in enumerate(["orthogonal", "beam"]):
            ax = axes[i][j]
            data = [samples[(target, metric, m)] for m in methods]
            ax.boxplot(data, labels=methods, showfliers=False, showmeans=True)
            ax.set_title(f"{target}: {metric} distance")
            ax.set_ylabel("absolute error (cm)")
            ax.grid(axis="y", alpha=0.3)
    save(fig, folder, "figure6.png")


def figure1_2(folder):
    data, names = captures(folder, "_cloud.csv")
    if not names:
        return
    cloud = np.loadtxt(os.path.join(data, names[0] + "_cloud.csv"), delimiter=",", skiprows=1)
    inlier = cloud[:, 3] > 0
    fig = plt.figure(figsize=(11, 4.5))
    for k, (elevation, azimuth) in enumerate([(-70, -90), (0, 0)]):
        ax = fig.add_subplot(1, 2, k + 1, projection="3d")
        ax.scatter(100 * cloud[~inlier, 0], 100 * cloud[~inlier, 2], -100 * cloud[~inlier, 1], s=1, c="red",
                   label="ROI points")
        ax.scatter(100 * cloud[inlier, 0], 100 * cloud[inlier, 2], -100 * cloud[inlier, 1], s=1, c="blue",
                   label="RANSAC inliers")
        ax.view_init(elev=elevation, azim=azimuth)
        ax.set_xlabel("x (cm)")
        ax.set_ylabel("z (cm)")
        ax.set_zlabel("-y (cm)")
        ax.legend(loc="upper left", markerscale=6)
    fig.suptitle(f"RANSAC plane over the ROI cloud ({names[0]})")
    save(fig, folder, "figure1_2.png")


def figure4(folder):
    data, names = captures(folder, "_laser.csv")
    if not names:
        return
    fig, axes = plt.subplots(1, len(names), figsize=(5.5 * len(names), 4.5), squeeze=False)
    for ax, name in zip(axes[0], names):
        laser = np.loadtxt(os.path.join(data, name + "_laser.csv"), delimiter=",", skiprows=1)
        ax.plot(laser[:, 0], laser[:, 1], ".", color="blue", label="raw laser points")
        ax.plot(laser[:, 2], laser[:, 3], "-", color="red", label="least-squares line")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_title(name)
        ax.legend()
    save(fig, folder, "figure4.png")


def main():
    if len(sys.argv) != 2:
        print("usage: plot_figures.py RESULTS_FOLDER", file=sys.stderr)
        return 2
    folder = sys.argv[1]
    if not os.path.isfile(os.path.join(folder, "errors.csv")):
        print(f"plot_figures.py: {folder}/errors.csv: missing; run lkcalib experiment first", file=sys.stderr)
        return 2
    figure6(folder)
    figure1_2(folder)
    figure4(folder)
    return 0


if __name__ == "__main__":
    sys.exit(main())
