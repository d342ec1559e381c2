#include "fascia/shape/frame_cloud.hpp"

#include <stdexcept>

namespace fascia {
namespace {

const std::vector<Vec3>& checked(const std::vector<Vec3>& frames) {
  if (frames.empty()) throw std::invalid_argument("radial shape function: no frames");
  for (const Vec3& x : frames) {
    if (!x.allFinite()) throw std::invalid_argument("radial shape function: non-finite frame position");
  }
  return frames;
}

}  // namespace

FrameCloud::FrameCloud(const std::vector<Vec3>& frames, double bucket_size)
    : hull_(affine_hull(checked(frames))),
      spacing_(typical_spacing(hull_, frames)),
      buckets_(hull_coordinates(hull_, frames), bucket_size > 0.0 ? bucket_size : spacing_) {}

std::vector<Vec3> FrameCloud::hull_coordinates(const AffineHull& hull, const std::vector<Vec3>& frames) {
  std::vector<Vec3> y;
  y.reserve(frames.size());
  for (const Vec3& x : frames) y.push_back(hull.coordinates(x));
  return y;
}

}  // namespace fascia
