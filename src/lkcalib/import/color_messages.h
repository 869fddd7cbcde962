// A colour camera's ROS messages into the dataset's colour stream: sensor_msgs/Image in the
// encodings of sensor_msgs/image_encodings.h a colour or grey camera publishes (rgb8,
// bgr8, rgba8, bgra8, mono8, and mono16 to its high byte, as OpenCV's imread does with
// 16-bit PNGs) as 8-bit RGB, and sensor_msgs/CameraInfo's K and D (distortion_model
// plumb_bob with up to 5 coefficients, equidistant with 4, or none) as the camera model.
#pragma once

#include <string>

#include "lkcalib/import/ros_messages.h"
#include "lkcalib/sensor/color_image.h"
#include "lkcalib/sensor/pinhole_camera.h"

namespace lkcalib {

// InputError naming `where` on another encoding, or a step or data size that does not fit.
ColorImage ToColorImage(const ImageMessage& image, const std::string& where);

// InputError naming `where` and the field: zero focal lengths (an uncalibrated camera),
// skew, a distortion model the camera model does not hold (rational_polynomial ...).
PinholeCamera ToPinholeCamera(const CameraInfoMessage& info, const std::string& where);

}  // namespace lkcalib
