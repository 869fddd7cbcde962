// CDR (OMG XCDR1, the encoding ROS 2's rmw writes and MCAP calls "cdr") decoding of the
// three sensor_msgs a capture is made of: a 4-byte encapsulation header (0x00 0x01
// little-endian, 0x00 0x00 big-endian, then 2 option bytes), then the fields in order,
// each primitive aligned to its size from the end of the header, strings as a uint32
// length counting a terminating NUL, sequences as a uint32 count. Field order is the
// .msg definitions' (sensor_msgs/msg/LaserScan, Image, CameraInfo with its lower-case
// d, k, r, p arrays). Every read is bounds-checked: truncated or inconsistent bytes are
// an InputError naming `where` and the field.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "lkcalib/import/ros_messages.h"

namespace lkcalib {

LaserScanMessage DecodeCdrLaserScan(const std::uint8_t* data, size_t size,
                                    const std::string& where);
ImageMessage DecodeCdrImage(const std::uint8_t* data, size_t size, const std::string& where);
CameraInfoMessage DecodeCdrCameraInfo(const std::uint8_t* data, size_t size,
                                      const std::string& where);

}  // namespace lkcalib
