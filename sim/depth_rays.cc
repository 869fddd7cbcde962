#include "sim/depth_rays.h"

#include <cmath>

namespace lkcalib::sim {
namespace internal {

TileRays TileRaysOf(const RigidTransform& world_from_depth, const DepthCameraConfig& config) {
  TileRays rays;
  const Eigen::Matrix3f rotation = world_from_depth.rotation.cast<float>();
  const Eigen::Vector3f origin = world_from_depth.translation.cast<float>();
  for (int e = 0; e < 9; ++e) rays.rotation[e / 3][e % 3] = rotation(e / 3, e % 3);
  for (int e = 0; e < 3; ++e) rays.origin[e] = origin(e);
  rays.cx = static_cast<float>(config.cx);
  rays.cy = static_cast<float>(config.cy);
  rays.inv_fx = static_cast<float>(1.0 / (config.unit_fx > 0 ? config.unit_fx : config.fx));
  rays.inv_fy = static_cast<float>(1.0 / (config.unit_fy > 0 ? config.unit_fy : config.fy));
  return rays;
}

void SnapTileHits(const double* exact_planes, RTCRayHit16* rayhit, const int* valid) {
  RTCRay16& ray = rayhit->ray;
  RTCHit16& hit = rayhit->hit;
  for (int i = 0; i < 16; ++i) {
    if (!valid[i] || hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
    const double* plane = exact_planes + 4 * static_cast<size_t>(hit.geomID[i]);
    if (std::isnan(plane[0])) continue;
    const double dx = ray.dir_x[i], dy = ray.dir_y[i], dz = ray.dir_z[i];
    const double ox = ray.org_x[i], oy = ray.org_y[i], oz = ray.org_z[i];
    const double along = plane[0] * dx + (plane[1] * dy + plane[2] * dz);
    if (!(std::abs(along) > 1e-12)) continue;
    const double t = (plane[3] - (plane[0] * ox + (plane[1] * oy + plane[2] * oz))) / along;
    if (!(t > 0)) continue;
    ray.tfar[i] = static_cast<float>(t);
    hit.Ng_x[i] = static_cast<float>(plane[0]);
    hit.Ng_y[i] = static_cast<float>(plane[1]);
    hit.Ng_z[i] = static_cast<float>(plane[2]);
  }
}

}  // namespace internal

using internal::CastBareTileAvx512;
using internal::FillTile;
using internal::InitCoherentContext;
using internal::kTile;
using internal::RayTile;
using internal::TileRays;
using internal::TileRaysOf;
using internal::UseAvx512Tiles;

void CastBareDepthRays(const Scene& scene, const RigidTransform& world_from_depth,
                       const DepthCameraConfig& config, std::vector<float>* distances) {
  distances->assign(static_cast<size_t>(config.width) * config.height,
                    std::numeric_limits<float>::infinity());
  const int tile_rows = (config.height + kTile - 1) / kTile;
  const int tile_columns = (config.width + kTile - 1) / kTile;
  RTCIntersectContext context;
  InitCoherentContext(&context);
  RayTile tile;
  // The rays made as the renderer makes them (sixteen lanes at a time where it does).
  const bool wide = UseAvx512Tiles();
  const TileRays rays = TileRaysOf(world_from_depth, config);
  for (int tile_row = 0; tile_row < tile_rows; ++tile_row) {
    for (int tile_column = 0; tile_column < tile_columns; ++tile_column) {
      const int u0 = tile_column * kTile, v0 = tile_row * kTile;
      if (wide && u0 + kTile <= config.width && v0 + kTile <= config.height) {
        CastBareTileAvx512(rays, scene.handle(), &context, &tile.rayhit, tile.valid, u0, v0,
                           config.width, distances->data());
        continue;
      }
      FillTile(rays, config.width, config.height, u0, v0, nullptr, nullptr, &tile);
      rtcIntersect16(tile.valid, scene.handle(), &context, &tile.rayhit);
      for (int i = 0; i < 16; ++i) {
        if (!tile.valid[i]) continue;
        (*distances)[static_cast<size_t>(v0 + i / kTile) * config.width + u0 + i % kTile] =
            tile.rayhit.ray.tfar[i];
      }
    }
  }
}

}  // namespace lkcalib::sim
