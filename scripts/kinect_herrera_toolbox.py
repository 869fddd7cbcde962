"""The Kinect calibration toolbox's OpenCV YAML as the kinect_herrera scripts read it."""
import math
import re


def toolbox_matrix(path, key):
    """The data of an !!opencv-matrix of the toolbox's YAML (save_calib_yml.m's layout), row by
    row, as a flat list."""
    text = open(path).read()
    m = re.search(r"^" + key + r": !!opencv-matrix.*?data: \[([^\]]*)\]", text, re.S | re.M)
    return [float(x) for x in m.group(1).split(",")]


def against_toolbox_link(color_plane, depth_plane, dr, dt):
    """A colour camera's plane (normal, distance) carried into the depth frame by the toolbox's
    link (n_d = dR^T n, d_d = d - n . dt; dR row-major) against a depth plane: the angle between
    the normals (deg) and the depth plane's distance less the carried one's (mm)."""
    n, d = color_plane
    nd = [sum(dr[3 * k + i] * n[k] for k in range(3)) for i in range(3)]
    dd = d - sum(n[i] * dt[i] for i in range(3))
    m, dm = depth_plane
    cos = max(-1.0, min(1.0, sum(a * b for a, b in zip(nd, m))))
    return math.degrees(math.acos(abs(cos))), 1e3 * (dm - dd)
