// JPEG files through libjpeg (IJG's libjpeg API, as libjpeg-turbo implements it): baseline
// and progressive, grey or colour (YCbCr, RGB, CMYK/YCCK refused), decoded to 8-bit RGB as
// libjpeg's own colour conversion gives it (the Kinect toolbox's NNNN-c1.jpg frames). A
// corrupt or truncated file is an InputError naming it, never a partial image: libjpeg's
// warnings (a premature end of data it would fill with grey) are errors here.
#pragma once

#include <array>
#include <string>

#include "lkcalib/sensor/color_image.h"

namespace lkcalib {

ColorImage ReadColorJpeg(const std::string& path);
// The same from bytes in memory (`source` names them in errors): the fuzz target's entry.
ColorImage DecodeColorJpeg(const std::string& bytes, const std::string& source);
// Only the header: width and height, without decoding the pixels.
std::array<int, 2> JpegSize(const std::string& bytes, const std::string& source);

}  // namespace lkcalib
