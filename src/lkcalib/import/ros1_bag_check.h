// The structure of a ROS1 bag (format 2.0, ROS wiki "Bags/Format/2.0"), checked before
// rosbag_storage reads it. rosbag_storage trusts every length and offset in the file: a
// truncated or corrupt bag makes it allocate what a length field says (4 GiB) or read
// past its buffers. This check walks what rosbag will read and refuses, with the byte
// offset and the field, a bag where any of it does not hold:
//   - the "#ROSBAG V2.0\n" line, then records <header_len u32><header><data_len u32><data>,
//     every header a list of <len u32><name>=<value> fields with a one-byte `op`;
//   - the bag header first; its index_pos at the first of conn_count connection records
//     (op 7) followed by chunk_count chunk infos (op 6), each chunk_pos at a chunk;
//   - every chunk (op 5) "none", "bz2" or "lz4" (roslz4's stream), decompressing to
//     exactly its `size` (growing with the output, so a lying size costs nothing), and
//     holding only whole message (op 2) and connection records;
//   - every index record (op 4, ver 1) after a chunk pointing at that chunk's messages of
//     its connection;
//   - every message on a sensor_msgs/LaserScan, Image or CameraInfo connection holding
//     the arrays and strings its lengths claim (ROS1 serialisation), so the generated
//     deserialisers never size a vector from a corrupt count.
// What rosbag accepts is accepted, so the writers' quirks that rosbag reads past are not
// refusals here (rosbag_storage's bag.cpp is the reference: what it reads, how far):
//   1. Index records (op 4) whose data_len is 20 x count, not 12 x count: rosbag of 2010
//      (ROS C Turtle/Diamondback) wrote it so, e.g. CCNYRoboticsLab/scan_tools'
//      laser_scan_matcher/demo/demo.bag (commit e2c9571). rosbag's
//      readConnectionIndexRecord200 reads 12 x count bytes and ignores data_len, so the
//      next record starts there: the walk follows count too.
//   2. A bag closed without a message: conn_count and chunk_count 0, index_pos at the end
//      of the file (rosbag reads no index records there, and 0 messages).
//   3. Several connections on one topic (publishers with different caller ids, or the same
//      one restarted) and chunks out of time order (a bag merged or written by a tool):
//      rosbag's View joins and sorts them; nothing here depends on either.
#pragma once

#include <string>

namespace lkcalib {

// Throws InputError "PATH: byte N: FIELD: expected ..." on the first problem.
void CheckRos1BagStructure(const std::string& path);

}  // namespace lkcalib
