// Writes the MCAP fixtures of the importer's tests from a lkcalib dataset, with the MCAP
// project's own writer (@mcap/core) and Foxglove's CDR serialiser
// (@foxglove/rosmsg2-serialization): an independent writer, so the C++ reader is checked
// against the format, not against itself. The outputs are committed; CI needs no npm.
//
//   cd tests/data/mcap && npm ci && build/src/lkcalib simulate --config sim.yaml --out /tmp/ds
//   node make_mcap_fixtures.mjs /tmp/ds .
//
// Pose k is recorded statically from t0 + k * 3.5 s: CameraInfo and a 16UC1 depth Image at
// 30 Hz, LaserScan at 10 Hz with per-scan offsets (0, -2 mm, +1 mm, -0.3 m, +2 mm) so that
// only a per-beam median gives the dataset's ranges back; invalid beams are NaN, +inf and
// range_max + 1 in turn. Files:
//   capture_zstd.mcap   5 poses, 2 frames and 5 scans each; zstd chunks, full summary
//                       (chunk indexes, statistics, summary offsets): read through the index
//   capture_lz4.mcap    poses 0-1, lz4 chunks, summary: through the index
//   capture_chunks_unindexed.mcap  poses 0-1, uncompressed chunks, no summary: linear scan
//   capture_unchunked.mcap         poses 0-1, messages in the data section: linear scan
// With a colour capture and `--color` (build/src/lkcalib simulate --config ../color/sim.yaml
// --out /tmp/cds; node make_mcap_fixtures.mjs /tmp/cds . --color), only:
//   capture_color.mcap  3 poses, 1 frame each, plus the colour frame in bgr8 with its
//                       CameraInfo (plumb_bob) on /camera/color/{image_raw,camera_info}
import fs from "node:fs";
import path from "node:path";
import { McapWriter } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageWriter } from "@foxglove/rosmsg2-serialization";
import lz4 from "lz4js";
import zstd from "@foxglove/wasm-zstd";
import pngjs from "pngjs";

const HEADER = `builtin_interfaces/Time stamp
string frame_id`;
const TIME = `int32 sec
uint32 nanosec`;
const SEP = "\n================================================================================\n";
const DEFS = {
  "sensor_msgs/msg/LaserScan": `std_msgs/Header header
float32 angle_min
float32 angle_max
float32 angle_increment
float32 time_increment
float32 scan_time
float32 range_min
float32 range_max
float32[] ranges
float32[] intensities${SEP}MSG: std_msgs/Header
${HEADER}${SEP}MSG: builtin_interfaces/Time
${TIME}`,
  "sensor_msgs/msg/Image": `std_msgs/Header header
uint32 height
uint32 width
string encoding
uint8 is_bigendian
uint32 step
uint8[] data${SEP}MSG: std_msgs/Header
${HEADER}${SEP}MSG: builtin_interfaces/Time
${TIME}`,
  "sensor_msgs/msg/CameraInfo": `std_msgs/Header header
uint32 height
uint32 width
string distortion_model
float64[] d
float64[9] k
float64[9] r
float64[12] p
uint32 binning_x
uint32 binning_y
sensor_msgs/RegionOfInterest roi${SEP}MSG: std_msgs/Header
${HEADER}${SEP}MSG: builtin_interfaces/Time
${TIME}${SEP}MSG: sensor_msgs/RegionOfInterest
uint32 x_offset
uint32 y_offset
uint32 height
uint32 width
bool do_rectify`,
};
const OFFSETS = [0.0, -0.002, 0.001, -0.3, 0.002];

// A minimal YAML reader for the manifest's streams and pose files (lkcalib-dataset/2: the
// fields used here).
function readManifest(folder) {
  const text = fs.readFileSync(path.join(folder, "dataset.yaml"), "utf8");
  const stream = (name) => {
    const line = text.split("\n").find((l) => l.startsWith("  " + name + ": {kind:"));
    if (!line) return null;
    const body = line.slice(line.indexOf("{") + 1, line.lastIndexOf("}"));
    const fields = {};
    for (const m of body.matchAll(/(\w+): (\[[^\]]*\]|[^,]+)/g)) {
      const value = m[2].trim();
      fields[m[1]] = value.startsWith("[") ? value.slice(1, -1).split(",").map(Number)
        : (Number.isNaN(Number(value)) ? value : Number(value));
    }
    return fields;
  };
  const poses = [];
  for (const line of text.split("\n")) {
    const m = line.match(/^\s+files: \{(.*)\}/);
    if (!m) continue;
    poses.push(Object.fromEntries(m[1].split(",").map((kv) => kv.split(":").map((s) => s.trim()))));
  }
  return { camera: stream("depth"), laser: stream("laser"), color: stream("color"), poses };
}

function stamp(t) {
  const sec = Math.floor(t);
  return { sec, nanosec: Math.round((t - sec) * 1e9) };
}

async function writeFixture(out, manifest, folder, poseCount, frames, options) {
  const chunks = [];
  let written = 0n;
  const writable = {
    position: () => written,
    async write(buffer) { chunks.push(Buffer.from(buffer)); written += BigInt(buffer.byteLength); },
  };
  const writer = new McapWriter({ writable, ...options });
  await writer.start({ profile: "ros2", library: "lkcalib fixtures (@mcap/core)" });
  const channels = {};
  const serialisers = {};
  for (const [topic, type] of [["/scan", "sensor_msgs/msg/LaserScan"],
    ["/camera/depth/image_raw", "sensor_msgs/msg/Image"],
    ["/camera/depth/camera_info", "sensor_msgs/msg/CameraInfo"],
    ["/camera/rgb/image_raw", "sensor_msgs/msg/Image"],
    ...(options.color ? [["/camera/color/image_raw", "sensor_msgs/msg/Image"],
      ["/camera/color/camera_info", "sensor_msgs/msg/CameraInfo"]] : [])]) {
    const schema = await writer.registerSchema({ name: type, encoding: "ros2msg",
      data: new TextEncoder().encode(DEFS[type]) });
    channels[topic] = await writer.registerChannel({ topic, schemaId: schema, messageEncoding: "cdr", metadata: new Map() });
    serialisers[topic] = new MessageWriter(parse(DEFS[type], { ros2: true }));
  }
  let sequence = 0;
  const add = async (topic, t, message) => {
    const time = BigInt(Math.round(t * 1e6)) * 1000n;
    await writer.addMessage({ channelId: channels[topic], sequence: sequence++, logTime: time,
      publishTime: time, data: serialisers[topic].writeMessage(message) });
  };
  const { camera, laser } = manifest;
  const t0 = 1700000000.0;
  for (let k = 0; k < Math.min(poseCount, manifest.poses.length); ++k) {
    const pose = manifest.poses[k];
    const start = t0 + k * 3.5;
    const png = pngjs.PNG.sync.read(fs.readFileSync(path.join(folder, pose.depth)), { skipRescale: true });
    const depth = new Uint8Array(png.width * png.height * 2);
    for (let i = 0; i < png.width * png.height; ++i) {
      const v = png.data[4 * i];
      depth[2 * i] = v & 0xff;
      depth[2 * i + 1] = v >> 8;
    }
    const lines = fs.readFileSync(path.join(folder, pose.laser), "utf8").trim().split("\n").slice(1);
    const ranges = lines.map((l) => l.split(",")[2]).map((r) => (r === "" ? null : Number(r)));
    const header = (t, frame) => ({ stamp: stamp(t), frame_id: frame });
    for (let f = 0; f < frames; ++f) {
      const t = start + f / 30;
      await add("/camera/depth/camera_info", t, {
        header: header(t, "camera_depth_optical_frame"), height: camera.height, width: camera.width,
        distortion_model: "plumb_bob", d: [0, 0, 0, 0, 0],
        k: [camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1],
        r: [1, 0, 0, 0, 1, 0, 0, 0, 1],
        p: [camera.fx, 0, camera.cx, 0, 0, camera.fy, camera.cy, 0, 0, 0, 1, 0],
        binning_x: 0, binning_y: 0,
        roi: { x_offset: 0, y_offset: 0, height: 0, width: 0, do_rectify: false },
      });
      await add("/camera/depth/image_raw", t, {
        header: header(t, "camera_depth_optical_frame"), height: png.height, width: png.width,
        encoding: "16UC1", is_bigendian: 0, step: 2 * png.width, data: depth,
      });
    }
    await add("/camera/rgb/image_raw", start, {
      header: header(start, "camera_rgb_optical_frame"), height: 1, width: 1, encoding: "rgb8",
      is_bigendian: 0, step: 3, data: new Uint8Array(3),
    });
    if (options.color && pose.color) {
      // The colour frame in bgr8 (the byte order most drivers publish), with its CameraInfo.
      const c = manifest.color;
      const image = pngjs.PNG.sync.read(fs.readFileSync(path.join(folder, pose.color)));
      const bgr = new Uint8Array(image.width * image.height * 3);
      for (let i = 0; i < image.width * image.height; ++i) {
        bgr[3 * i] = image.data[4 * i + 2];
        bgr[3 * i + 1] = image.data[4 * i + 1];
        bgr[3 * i + 2] = image.data[4 * i];
      }
      const t = start + 0.005;
      await add("/camera/color/camera_info", t, {
        header: header(t, "camera_color_optical_frame"), height: c.height, width: c.width,
        distortion_model: "plumb_bob", d: c.coefficients,
        k: [c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1], r: [1, 0, 0, 0, 1, 0, 0, 0, 1],
        p: [c.fx, 0, c.cx, 0, 0, c.fy, c.cy, 0, 0, 0, 1, 0], binning_x: 0, binning_y: 0,
        roi: { x_offset: 0, y_offset: 0, height: 0, width: 0, do_rectify: false },
      });
      await add("/camera/color/image_raw", t, {
        header: header(t, "camera_color_optical_frame"), height: image.height, width: image.width,
        encoding: "bgr8", is_bigendian: 0, step: 3 * image.width, data: bgr,
      });
    }
    for (let s = 0; s < OFFSETS.length; ++s) {
      const t = start + 0.01 + s * 0.01;
      const invalid = [NaN, Infinity, laser.range_max + 1];
      await add("/scan", t, {
        header: header(t, "laser"), angle_min: laser.angle_min,
        angle_max: laser.angle_min + (laser.beams - 1) * laser.angle_increment,
        angle_increment: laser.angle_increment, time_increment: 0.1 / laser.beams, scan_time: 0.1,
        range_min: laser.range_min, range_max: laser.range_max,
        ranges: Float32Array.from(ranges.map((r, i) => (r === null ? invalid[i % 3] : r + OFFSETS[s]))),
        intensities: Float32Array.from(ranges.map(() => 100)),
      });
    }
  }
  await writer.end();
  fs.writeFileSync(out, Buffer.concat(chunks));
  console.log(`wrote ${out} (${Buffer.concat(chunks).length} bytes)`);
}

const [folder, outDir, mode] = process.argv.slice(2);
const manifest = readManifest(folder);
await zstd.isLoaded;
const indexed = { useStatistics: true, useSummaryOffsets: true, useChunks: true, useChunkIndex: true,
  useMessageIndex: true, repeatSchemas: true, repeatChannels: true };
const unindexed = { useStatistics: false, useSummaryOffsets: false, useChunks: true, useChunkIndex: false,
  useMessageIndex: false, repeatSchemas: false, repeatChannels: false, useAttachmentIndex: false,
  useMetadataIndex: false };
if (mode === "--color") {
  // capture_color.mcap: a colour capture (tests/data/color/sim.yaml), 3 poses, zstd, indexed.
  await writeFixture(path.join(outDir, "capture_color.mcap"), manifest, folder, 3, 1, {
    ...indexed, color: true,
    compressChunk: (data) => ({ compression: "zstd", compressedData: Uint8Array.from(zstd.compress(data, 19)) }) });
  process.exit(0);
}
await writeFixture(path.join(outDir, "capture_zstd.mcap"), manifest, folder, 5, 2, {
  ...indexed, compressChunk: (data) => ({ compression: "zstd", compressedData: Uint8Array.from(zstd.compress(data, 19)) }) });
await writeFixture(path.join(outDir, "capture_lz4.mcap"), manifest, folder, 2, 1, {
  ...indexed, compressChunk: (data) => ({ compression: "lz4", compressedData: Uint8Array.from(lz4.compress(data)) }) });
await writeFixture(path.join(outDir, "capture_chunks_unindexed.mcap"), manifest, folder, 2, 1, unindexed);
await writeFixture(path.join(outDir, "capture_unchunked.mcap"), manifest, folder, 2, 1,
  { ...unindexed, useChunks: false });
