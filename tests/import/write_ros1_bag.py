#!/usr/bin/python3
"""Writes a lkcalib dataset as a ROS1 bag with Debian's python3-rosbag and
python3-sensor-msgs: an independent writer for the importer's tests (the C++ side reads
it through rosbag_storage).

Pose k is recorded statically from t0 + k * (0.5 + gap): sensor_msgs/CameraInfo and a
depth sensor_msgs/Image at 30 Hz for 0.5 s, and sensor_msgs/LaserScan at 10 Hz. The scans
of a pose are the dataset's scan with per-scan offsets (0, -2 mm, +1 mm, -0.3 m, +2 mm),
so that only a per-beam median gives the dataset's ranges back; invalid beams are written
as NaN, +inf and range_max + 1 in turn.

Usage: write_ros1_bag.py DATASET OUT.bag [--compression none|bz2|lz4]
                         [--encoding 16UC1|32FC1] [--gap SECONDS] [--frames N] [--scans N]
                         [--publishers N] [--reverse] [--empty] [--laser-only]
                         [--color-encoding rgb8|bgr8|mono8]

--publishers 2 records each topic through two connections (two caller ids, alternating),
as a bag of a restarted or duplicated node has them; --reverse writes the poses last to
first, so the chunks are out of time order (small chunks: one a pose or less); --empty
closes the bag without a message; --laser-only writes the scans alone. A dataset with a
colour stream has its images written on /camera/rgb/image_raw (one a pose, 0.1 s after the
pose starts, in --color-encoding; mono8 as the grey of the red channel) with their
CameraInfo on /camera/rgb/camera_info; without one, a 1 x 1 rgb8 image stands there.
"""
import argparse
import math
import os

import genpy
import numpy
import rosbag
import yaml
from PIL import Image as PilImage
from sensor_msgs.msg import CameraInfo, Image, LaserScan

OFFSETS = [0.0, -0.002, 0.001, -0.3, 0.002]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("dataset")
    parser.add_argument("out")
    parser.add_argument("--compression", default="none", choices=["none", "bz2", "lz4"])
    parser.add_argument("--encoding", default="16UC1", choices=["16UC1", "32FC1"])
    parser.add_argument("--gap", type=float, default=3.0)
    parser.add_argument("--frames", type=int, default=15, help="depth frames a pose (30 Hz)")
    parser.add_argument("--scans", type=int, default=5, help="laser scans a pose (10 Hz), at most 5")
    parser.add_argument("--publishers", type=int, default=1)
    parser.add_argument("--reverse", action="store_true")
    parser.add_argument("--empty", action="store_true")
    parser.add_argument("--laser-only", action="store_true")
    parser.add_argument("--color-encoding", default="rgb8", choices=["rgb8", "bgr8", "mono8"])
    args = parser.parse_args()
    if args.empty:
        rosbag.Bag(args.out, "w").close()
        return
    with open(os.path.join(args.dataset, "dataset.yaml")) as f:
        manifest = yaml.safe_load(f)
    # lkcalib-dataset/2: the streams by name, each of a kind; a pose's files by stream.
    streams = manifest["streams"]
    depth_name = next(name for name, s in streams.items() if s["kind"] == "depth")
    laser_name = next(name for name, s in streams.items() if s["kind"] == "laser")
    cam, laser = streams[depth_name], streams[laser_name]
    color_name = next((name for name, s in streams.items() if s["kind"] == "color"), None)
    t0 = 1700000000.0
    written = [0]

    def write(bag, topic, message, t):
        caller = "/recorder_%d" % (written[0] % args.publishers)
        written[0] += 1
        header = {"callerid": caller, "topic": topic, "type": message._type,
                  "md5sum": message._md5sum, "message_definition": message._full_text}
        bag.write(topic, message, t, connection_header=header)

    poses = list(enumerate(manifest["poses"]))
    if args.reverse:
        poses.reverse()
    threshold = 256 * 1024 if args.reverse else 768 * 1024
    with rosbag.Bag(args.out, "w", compression=args.compression,
                    chunk_threshold=threshold) as bag:
        for k, pose in poses:
            start = t0 + k * (0.5 + args.gap)
            depth = numpy.array(PilImage.open(os.path.join(args.dataset, pose["files"][depth_name])),
                                dtype=numpy.uint16)
            ranges = []
            with open(os.path.join(args.dataset, pose["files"][laser_name])) as f:
                next(f)
                for line in f:
                    fields = line.rstrip("\n").split(",")
                    ranges.append(float(fields[2]) if fields[2] else None)
            for frame in range(0 if args.laser_only else args.frames):
                t = genpy.Time.from_sec(start + frame / 30.0)
                info = CameraInfo()
                info.header.stamp = t
                info.header.frame_id = "camera_depth_optical_frame"
                info.height, info.width = cam["height"], cam["width"]
                info.distortion_model = "plumb_bob"
                info.D = [0.0] * 5
                info.K = [cam["fx"], 0.0, cam["cx"], 0.0, cam["fy"], cam["cy"], 0.0, 0.0, 1.0]
                info.R = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
                info.P = [cam["fx"], 0.0, cam["cx"], 0.0, 0.0, cam["fy"], cam["cy"], 0.0,
                          0.0, 0.0, 1.0, 0.0]
                write(bag, "/camera/depth/camera_info", info, t)
                image = Image()
                image.header = info.header
                image.height, image.width = depth.shape
                image.encoding = args.encoding
                image.is_bigendian = 0
                if args.encoding == "16UC1":
                    image.step = 2 * image.width
                    image.data = depth.astype("<u2").tobytes()
                else:
                    metres = depth.astype(numpy.float32) * numpy.float32(cam["depth_scale"])
                    metres[depth == 0] = numpy.nan
                    image.step = 4 * image.width
                    image.data = metres.astype("<f4").tobytes()
                write(bag, "/camera/depth/image_raw", image, t)
            for s, offset in enumerate(OFFSETS[:args.scans]):
                t = genpy.Time.from_sec(start + 0.05 + s * 0.1)
                scan = LaserScan()
                scan.header.stamp = t
                scan.header.frame_id = "laser"
                scan.angle_min = laser["angle_min"]
                scan.angle_increment = laser["angle_increment"]
                scan.angle_max = laser["angle_min"] + (laser["beams"] - 1) * laser["angle_increment"]
                scan.time_increment = 0.1 / laser["beams"]
                scan.scan_time = 0.1
                scan.range_min = laser["range_min"]
                scan.range_max = laser["range_max"]
                invalid = [math.nan, math.inf, laser["range_max"] + 1.0]
                scan.ranges = [r + offset if r is not None else invalid[i % 3]
                               for i, r in enumerate(ranges)]
                scan.intensities = [100.0] * len(ranges)
                write(bag, "/scan", scan, t)
            # Another image topic a user's bag would have, to be told apart by name.
            rgb = Image()
            rgb.header.stamp = genpy.Time.from_sec(start + 0.1)
            rgb.header.frame_id = "camera_rgb_optical_frame"
            if color_name is None:
                rgb.height, rgb.width, rgb.encoding, rgb.step = 1, 1, "rgb8", 3
                rgb.data = b"\x00\x00\x00"
            else:
                pixels = numpy.array(PilImage.open(os.path.join(
                    args.dataset, pose["files"][color_name])).convert("RGB"), dtype=numpy.uint8)
                if args.color_encoding == "bgr8":
                    pixels = pixels[:, :, ::-1]
                elif args.color_encoding == "mono8":
                    pixels = pixels[:, :, 0]
                rgb.height, rgb.width = pixels.shape[0], pixels.shape[1]
                rgb.encoding = args.color_encoding
                rgb.step = rgb.width * (1 if args.color_encoding == "mono8" else 3)
                rgb.data = numpy.ascontiguousarray(pixels).tobytes()
                c = streams[color_name]
                info = CameraInfo()
                info.header = rgb.header
                info.height, info.width = c["height"], c["width"]
                info.distortion_model = c.get("distortion", "plumb_bob")
                info.D = list(c.get("coefficients", [0.0] * 5))
                info.K = [c["fx"], 0.0, c["cx"], 0.0, c["fy"], c["cy"], 0.0, 0.0, 1.0]
                info.R = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
                info.P = [c["fx"], 0.0, c["cx"], 0.0, 0.0, c["fy"], c["cy"], 0.0,
                          0.0, 0.0, 1.0, 0.0]
                if not args.laser_only:
                    write(bag, "/camera/rgb/camera_info", info, genpy.Time.from_sec(start + 0.1))
            if not args.laser_only:
                write(bag, "/camera/rgb/image_raw", rgb, genpy.Time.from_sec(start + 0.1))


if __name__ == "__main__":
    main()
