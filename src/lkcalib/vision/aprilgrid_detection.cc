#include "lkcalib/vision/aprilgrid_detection.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "lkcalib/vision/board_detection.h"

#ifdef LKCALIB_HAVE_APRILTAG
extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h11.h>
}
#endif

namespace lkcalib {

#ifdef LKCALIB_HAVE_APRILTAG

namespace {

struct Family {
  const char* name;
  apriltag_family_t* (*create)();
  void (*destroy)(apriltag_family_t*);
};

constexpr Family kFamilies[] = {{"tag36h11", tag36h11_create, tag36h11_destroy},
                                {"tag25h9", tag25h9_create, tag25h9_destroy},
                                {"tag16h5", tag16h5_create, tag16h5_destroy}};

const Family* FamilyNamed(const std::string& name) {
  for (const Family& f : kFamilies) {
    if (name == f.name) return &f;
  }
  return nullptr;
}

}  // namespace

GreyPicture DrawAprilgrid(const BoardTarget& target, int texels) {
  const Family* chosen = FamilyNamed(target.dictionary);
  if (!chosen) return GreyPicture();
  std::unique_ptr<apriltag_family_t, void (*)(apriltag_family_t*)> family(chosen->create(),
                                                                          chosen->destroy);
  const int bits = family->width_at_border;  // the black square, in bits
  const int side = bits * texels;
  const int gap = static_cast<int>(std::lround(target.spacing * side));
  const int border = (family->total_width - bits) / 2;
  GreyPicture picture;
  picture.tag_texels = side;
  picture.rows = target.rows * side + (target.rows - 1) * gap;
  picture.cols = target.cols * side + (target.cols - 1) * gap;
  picture.pixels.assign(static_cast<size_t>(picture.rows) * picture.cols, 255);
  const int tags = std::min(target.rows * target.cols, static_cast<int>(family->ncodes));
  for (int k = 0; k < tags; ++k) {
    std::unique_ptr<image_u8_t, void (*)(image_u8_t*)> tag(apriltag_to_image(family.get(), k),
                                                           image_u8_destroy);
    const int c = k % target.cols, r = target.rows - 1 - k / target.cols;  // top first
    for (int y = 0; y < side; ++y) {
      for (int x = 0; x < side; ++x) {
        picture.pixels[static_cast<size_t>(r * (side + gap) + y) * picture.cols + c * (side + gap) +
                       x] = tag->buf[(y / texels + border) * tag->stride + x / texels + border];
      }
    }
  }
  return picture;
}

bool AprilgridDetectionAvailable() { return true; }

bool DetectAprilgrid(const std::vector<std::uint8_t>& grey, int width, int height,
                     const BoardTarget& target, std::vector<AprilgridCorner>* corners,
                     std::string* problem) {
  const Family* family = FamilyNamed(target.dictionary);
  if (!family) {
    *problem = "AprilTag family " + target.dictionary + " is not tag36h11, tag25h9 or tag16h5";
    return false;
  }
  std::unique_ptr<apriltag_family_t, void (*)(apriltag_family_t*)> tags(family->create(),
                                                                        family->destroy);
  std::unique_ptr<apriltag_detector_t, void (*)(apriltag_detector_t*)> detector(
      apriltag_detector_create(), apriltag_detector_destroy);
  apriltag_detector_add_family_bits(detector.get(), tags.get(), 2);
  detector->quad_decimate = 1.0f;  // full resolution: corners for calibration, not speed
  detector->nthreads = 1;          // deterministic, and the callers run poses in parallel
  detector->refine_edges = true;
  image_u8_t image{width, height, width, const_cast<std::uint8_t*>(grey.data())};
  zarray_t* found = apriltag_detector_detect(detector.get(), &image);
  const int board_tags = target.rows * target.cols;
  corners->clear();
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t* d = nullptr;
    zarray_get(found, i, &d);
    if (d->id >= board_tags) continue;
    for (int k = 0; k < 4; ++k)
      corners->push_back({4 * d->id + k, Eigen::Vector2d(d->p[k][0], d->p[k][1])});
  }
  apriltag_detections_destroy(found);
  std::sort(corners->begin(), corners->end(),
            [](const AprilgridCorner& a, const AprilgridCorner& b) { return a.id < b.id; });
  // A tag seen twice (a reflection, a second board) makes the board ambiguous: refused.
  for (size_t i = 1; i < corners->size(); ++i) {
    if ((*corners)[i].id == (*corners)[i - 1].id) {
      *problem = "tag " + std::to_string((*corners)[i].id / 4) + " found twice";
      corners->clear();
      return false;
    }
  }
  if (static_cast<int>(corners->size()) < kMinBoardPoints) {
    *problem = std::to_string(corners->size() / 4) + " of the board's " +
               std::to_string(board_tags) + " tags found, at least 2 needed";
    return false;
  }
  return true;
}

#else

bool AprilgridDetectionAvailable() { return false; }

GreyPicture DrawAprilgrid(const BoardTarget&, int) { return GreyPicture(); }

bool DetectAprilgrid(const std::vector<std::uint8_t>&, int, int, const BoardTarget&,
                     std::vector<AprilgridCorner>*, std::string* problem) {
  *problem = "aprilgrid boards need libapriltag (Debian libapriltag-dev), absent at build time";
  return false;
}

#endif

}  // namespace lkcalib
