#include "sim/scene.h"

#include <cmath>
#include <stdexcept>

namespace lkcalib::sim {

namespace {

// One Embree device a thread, made by its first scene and released when the thread ends
// (each scene holds a reference of its own, so a scene may outlive it). A device costs
// about 0.3 ms to make: one a scene was a sweep trial's largest fixed cost after the
// rays. One worker thread: the device is used from the caller's threads only, and
// Embree's own BVH build threads would not change results but do compete for the cores.
class ThreadDevice {
 public:
  ThreadDevice() : device_(rtcNewDevice("threads=1")) {}
  ~ThreadDevice() {
    if (device_ != nullptr) rtcReleaseDevice(device_);
  }
  ThreadDevice(const ThreadDevice&) = delete;
  ThreadDevice& operator=(const ThreadDevice&) = delete;
  RTCDevice get() const { return device_; }

 private:
  RTCDevice device_;
};

RTCDevice ThisThreadsDevice() {
  thread_local const ThreadDevice device;
  return device.get();
}

}  // namespace

Scene::Scene() {
  device_ = ThisThreadsDevice();
  if (device_ == nullptr) throw std::runtime_error("Embree: cannot create a device");
  rtcRetainDevice(device_);
  scene_ = rtcNewScene(device_);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
}

Scene::~Scene() {
  if (scene_ != nullptr) rtcReleaseScene(scene_);
  if (device_ != nullptr) rtcReleaseDevice(device_);
}

int Scene::AddRectangle(const Rectangle& rectangle) {
  RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 4));
  const double corners[4][2] = {
      {0, 0}, {rectangle.width, 0}, {rectangle.width, rectangle.height}, {0, rectangle.height}};
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d p =
        rectangle.world_from_surface * Eigen::Vector3d(corners[k][0], corners[k][1], 0.0);
    for (int c = 0; c < 3; ++c) vertices[3 * k + c] = static_cast<float>(p[c]);
  }
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), 2));
  const unsigned triangles[6] = {0, 1, 2, 0, 2, 3};
  for (int k = 0; k < 6; ++k) indices[k] = triangles[k];
  rtcCommitGeometry(geometry);
  const unsigned id = rtcAttachGeometry(scene_, geometry);
  rtcReleaseGeometry(geometry);
  const int index = static_cast<int>(rectangles_.size());
  rectangles_.push_back(rectangle);
  if (surface_of_geometry_.size() <= id) surface_of_geometry_.resize(id + 1, -1);
  surface_of_geometry_[id] = index;
  return index;
}

void Scene::AddBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double albedo,
                   const std::string& name, const RigidTransform& world_from_box, int furniture) {
  const Eigen::Vector3d size = hi - lo;
  // Each face: origin, s axis, t axis (right-handed so the normal points outwards).
  struct Face {
    Eigen::Vector3d origin, s_axis, t_axis;
    double width, height;
  };
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                        z = Eigen::Vector3d::UnitZ();
  const Face faces[6] = {
      {lo, y, x, size.y(), size.x()},                                       // bottom (-z)
      {Eigen::Vector3d(lo.x(), lo.y(), hi.z()), x, y, size.x(), size.y()},  // top (+z)
      {lo, x, z, size.x(), size.z()},                                       // -y
      {Eigen::Vector3d(lo.x(), hi.y(), lo.z()), z, x, size.z(), size.x()},  // +y
      {lo, z, y, size.z(), size.y()},                                       // -x
      {Eigen::Vector3d(hi.x(), lo.y(), lo.z()), y, z, size.y(), size.z()},  // +x
  };
  for (const Face& face : faces) {
    Rectangle rectangle;
    Eigen::Matrix3d box_from_surface;
    box_from_surface << face.s_axis, face.t_axis, face.s_axis.cross(face.t_axis);
    rectangle.world_from_surface.rotation = world_from_box.rotation * box_from_surface;
    rectangle.world_from_surface.translation = world_from_box * face.origin;
    rectangle.width = face.width;
    rectangle.height = face.height;
    rectangle.uniform_albedo = albedo;
    rectangle.name = name;
    rectangle.furniture = furniture;
    AddRectangle(rectangle);
  }
}

void Scene::Commit() { rtcCommitScene(scene_); }

Hit Scene::Resolve(unsigned geometry_id, const Eigen::Vector3d& origin,
                   const Eigen::Vector3d& direction, double distance) const {
  Hit hit;
  if (geometry_id == RTC_INVALID_GEOMETRY_ID || geometry_id >= surface_of_geometry_.size()) {
    return hit;
  }
  const int index = surface_of_geometry_[geometry_id];
  const Rectangle& rectangle = rectangles_[index];
  hit.valid = true;
  hit.surface = index;
  hit.on_target = rectangle.is_target;
  hit.distance = distance;
  hit.point = origin + distance * direction;
  hit.normal = rectangle.world_from_surface.rotation.col(2);
  if (hit.normal.dot(direction) > 0.0) hit.normal = -hit.normal;
  if (rectangle.albedo) {
    const Eigen::Vector3d local = rectangle.world_from_surface.Inverse() * hit.point;
    hit.albedo = rectangle.albedo(local.x(), local.y());
  } else {
    hit.albedo = rectangle.uniform_albedo;
  }
  return hit;
}

Hit Scene::Intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_min,
                     double t_max) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rayhit;
  rayhit.ray.org_x = static_cast<float>(origin.x());
  rayhit.ray.org_y = static_cast<float>(origin.y());
  rayhit.ray.org_z = static_cast<float>(origin.z());
  rayhit.ray.dir_x = static_cast<float>(direction.x());
  rayhit.ray.dir_y = static_cast<float>(direction.y());
  rayhit.ray.dir_z = static_cast<float>(direction.z());
  rayhit.ray.tnear = static_cast<float>(t_min);
  rayhit.ray.tfar = static_cast<float>(t_max);
  rayhit.ray.mask = 0xFFFFFFFFu;
  rayhit.ray.flags = 0;
  rayhit.ray.time = 0.0f;
  rayhit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rayhit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &context, &rayhit);
  if (rayhit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return Hit{};
  // Refine the distance in double precision against the surface's exact plane.
  const Rectangle& rectangle = rectangles_[surface_of_geometry_[rayhit.hit.geomID]];
  const Eigen::Vector3d n = rectangle.world_from_surface.rotation.col(2);
  const double denominator = n.dot(direction);
  double distance = rayhit.ray.tfar;
  if (std::abs(denominator) > 1e-12) {
    distance = n.dot(rectangle.world_from_surface.translation - origin) / denominator;
  }
  return Resolve(rayhit.hit.geomID, origin, direction, distance);
}

}  // namespace lkcalib::sim
