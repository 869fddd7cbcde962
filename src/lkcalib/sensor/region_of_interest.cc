#include "lkcalib/sensor/depth_image.h"

namespace lkcalib {

bool RegionOfInterest::Contains(double u, double v) const {
  if (box) return u >= (*box)[0] && u <= (*box)[2] && v >= (*box)[1] && v <= (*box)[3];
  bool inside = false;  // even-odd rule
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const auto& a = polygon[i];
    const auto& b = polygon[j];
    if ((a[1] > v) != (b[1] > v) && u < (b[0] - a[0]) * (v - a[1]) / (b[1] - a[1]) + a[0])
      inside = !inside;
  }
  return inside;
}

}  // namespace lkcalib
