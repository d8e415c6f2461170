#include "cgrasp/perception/PixelRays.h"

namespace cgrasp::perception {

PixelRays::PixelRays(const CameraModel& camera) : camera_(camera) {
  const size_t n = static_cast<size_t>(camera.width) * static_cast<size_t>(camera.height);
  x_.resize(n);
  y_.resize(n);
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const Eigen::Vector3d r = camera.rayInCamera(u, v);
      const size_t i = static_cast<size_t>(v) * static_cast<size_t>(camera.width) + u;
      x_[i] = static_cast<float>(r.x());
      y_[i] = static_cast<float>(r.y());
    }
  }
}

}  // namespace cgrasp::perception
