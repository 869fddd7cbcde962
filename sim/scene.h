// Embree 3 scene of the simulator: triangle meshes (target, floor, walls, furniture),
// each a Surface with an albedo looked up at the hit's surface coordinates. World frame:
// the laser's at the start of a capture (x forward, y left, z up, REP-103), floor at
// z = -laser_height.
#pragma once

#include <embree3/rtcore.h>

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lkcalib/geometry/plane.h"
#include "lkcalib/geometry/rigid_transform.h"

namespace lkcalib::sim {

// Albedo (0..1, at the laser's near-infrared wavelength) of a point of a planar
// surface, from its coordinates (s, t) in metres in the surface's own frame.
using AlbedoFunction = std::function<double(double s, double t)>;

// A planar rectangle [0, width] x [0, height] in its own frame, placed by
// world_from_surface (surface x = s, y = t, z = normal).
struct Rectangle {
  RigidTransform world_from_surface;
  double width = 1.0;
  double height = 1.0;
  AlbedoFunction albedo;  // empty: uniform `uniform_albedo`
  double uniform_albedo = 0.5;
  std::string name;
  bool is_target = false;
  int furniture = -1;  // index of the piece of SceneConfig::furniture it belongs to, or -1
};

struct Hit {
  bool valid = false;
  double distance = 0.0;  // along the (unit) ray, metres
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, facing the ray origin
  double albedo = 0.0;
  int surface = -1;
  bool on_target = false;
};

class Scene {
 public:
  Scene();
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  // Adds a rectangle (two triangles); returns its index. Call Commit() after the last.
  int AddRectangle(const Rectangle& rectangle);
  // A box (six rectangles) of uniform albedo, e.g. a table leg: axis-aligned in its own
  // frame between min_corner and max_corner, placed by world_from_box.
  void AddBox(const Eigen::Vector3d& min_corner, const Eigen::Vector3d& max_corner, double albedo,
              const std::string& name, const RigidTransform& world_from_box = RigidTransform(),
              int furniture = -1);
  void Commit();

  // Nearest hit along origin + t * direction (direction unit), t in [t_min, t_max].
  Hit Intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_min,
                double t_max) const;
  // Completes a hit from Embree's geometry id and the ray (albedo, normal, point).
  Hit Resolve(unsigned geometry_id, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
              double distance) const;

  bool IsValidGeometry(unsigned geometry_id) const {
    return geometry_id < surface_of_geometry_.size();
  }
  bool IsTarget(unsigned geometry_id) const {
    return geometry_id < surface_of_geometry_.size() && surface_of_geometry_[geometry_id] >= 0 &&
           rectangles_[surface_of_geometry_[geometry_id]].is_target;
  }

  // The rectangle an Embree geometry belongs to, or nullptr.
  const Rectangle* RectangleOf(unsigned geometry_id) const {
    return geometry_id < surface_of_geometry_.size() && surface_of_geometry_[geometry_id] >= 0
               ? &rectangles_[surface_of_geometry_[geometry_id]]
               : nullptr;
  }
  RTCScene handle() const { return scene_; }
  const std::vector<Rectangle>& rectangles() const { return rectangles_; }

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  std::vector<Rectangle> rectangles_;
  std::vector<int> surface_of_geometry_;
};

}  // namespace lkcalib::sim
