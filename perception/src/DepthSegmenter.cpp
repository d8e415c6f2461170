#include "DepthSegmenter.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cgrasp::perception {

namespace {

/// Components smaller than this are speckle and never merge into an object.
constexpr std::uint32_t kSpecklePixels = 5;
/// The merge grid never exceeds this many cells; a wider spread of candidates coarsens it.
constexpr double kMaxGridCells = 4.0e6;
/// Image neighbours are linked across at most this many pixels without a reading.
constexpr std::uint32_t kBridgePixels = 4;

}  // namespace

DepthSegmenter::DepthSegmenter(const PixelRays& rays, const DetectionOptions& options)
    : rays_(rays), options_(options), width_(rays.camera().width), height_(rays.camera().height) {
  const size_t n = static_cast<size_t>(width_) * static_cast<size_t>(height_);
  state_.assign(n, kNone);
  parent_.assign(n, 0);
  component_.assign(n, -1);
  // The per-candidate buffers at full size once, and emptied: their pages are touched here,
  // not in the first frame (a fresh page costs microseconds; a frame has thousands).
  auto prepare = [n](auto& v) {
    v.resize(n);
    v.clear();
  };
  prepare(seg_.pixel);
  prepare(seg_.height);
  prepare(seg_.foot_x);
  prepare(seg_.foot_z);
  prepare(seg_.order);
  prepare(comp_of_);
}

void DepthSegmenter::classify(const DepthImage& depth, const Plane& plane) {
  const CameraModel& cam = rays_.camera();
  // height = n . (R (d x, d y, d) + t) + offset = d (m . (x, y, 1)) + b, with m = R^T n.
  const Eigen::Vector3d m = cam.rotation.transpose() * plane.normal;
  const double b = plane.normal.dot(cam.translation) + plane.offset;
  const double mx = m.x(), my = m.y(), mz = m.z();
  const double lo = cam.min_depth, hi = cam.max_depth;
  const double noise3 = 3.0 * options_.depth_noise;
  const double table_band = options_.ransac.threshold;
  seg_.objects = 0;
  seg_.rejected_clusters = 0;
  seg_.in_band = 0;
  seg_.pixel.clear();
  seg_.height.clear();
  int valid = 0, inliers = 0;
  double sq = 0.0;
  const double* d = depth.depth.data();
  const size_t n = depth.depth.size();
  for (size_t i = 0; i < n; ++i) {
    const double z = d[i];
    state_[i] = kNone;
    // !(z >= lo) also catches NaN; 0 (no reading) is below any range.
    if (!(z > 0.0) || !(z >= lo) || !(z <= hi)) continue;
    ++valid;
    const double h = z * (mx * rays_.x(i) + my * rays_.y(i) + mz) + b;
    if (std::abs(h) <= table_band) {
      ++inliers;
      sq += h * h;
    }
    if (h >= std::max(options_.min_height, noise3 * z * z) && h <= options_.max_height) {
      state_[i] = kCandidate;
      seg_.pixel.push_back(static_cast<std::uint32_t>(i));
      seg_.height.push_back(static_cast<float>(h));
    }
  }
  seg_.valid_pixels = valid;
  seg_.table_inliers = inliers;
  seg_.table_rms = inliers > 0 ? std::sqrt(sq / inliers) : 0.0;

  // Flying pixels: a reading between a foreground and a background surface (or a lone
  // spike) differs from both neighbours along a row or a column by more than a surface
  // step. A missing neighbour counts as a step: mixed pixels border holes too.
  size_t kept = 0;
  for (size_t k = 0; k < seg_.pixel.size(); ++k) {
    const std::uint32_t i = seg_.pixel[k];
    const int u = static_cast<int>(i % static_cast<std::uint32_t>(width_));
    const int v = static_cast<int>(i / static_cast<std::uint32_t>(width_));
    const double z = d[i], t = jump(z);
    auto step = [&](size_t j) { return !(std::abs(d[j] - z) <= t); };
    const bool row = u > 0 && u + 1 < width_ && step(i - 1) && step(i + 1);
    const bool col = v > 0 && v + 1 < height_ && step(i - static_cast<size_t>(width_)) &&
                     step(i + static_cast<size_t>(width_));
    if (row || col) {
      state_[i] = kNone;
      continue;
    }
    seg_.pixel[kept] = i;
    seg_.height[kept] = seg_.height[k];
    ++kept;
  }
  seg_.pixel.resize(kept);
  seg_.height.resize(kept);
}

std::uint32_t DepthSegmenter::find(std::uint32_t i) {
  while (parent_[i] != i) {
    parent_[i] = parent_[parent_[i]];
    i = parent_[i];
  }
  return i;
}

void DepthSegmenter::connect(const DepthImage& depth) {
  const double* d = depth.depth.data();
  const auto w = static_cast<std::uint32_t>(width_);
  for (std::uint32_t i : seg_.pixel) parent_[i] = i;
  seg_.weak_links.clear();
  auto unite = [&](std::uint32_t i, std::uint32_t j) {
    // Smaller index as root keeps labels independent of the scan's details.
    const std::uint32_t a = find(i), b = find(j);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  };
  for (std::uint32_t i : seg_.pixel) {
    const std::uint32_t u = i % w;
    const double z = d[i], t = jump(z);
    auto link = [&](std::uint32_t j) {
      if (state_[j] == kCandidate && std::abs(d[j] - z) <= t) unite(i, j);
    };
    if (u > 0) link(i - 1);
    if (i >= w) {
      link(i - w);
      if (u > 0) link(i - w - 1);
      if (u + 1 < w) link(i - w + 1);
    }
    // Across a short run of missing readings (structured light leaves them along rims and
    // edges, and behind occluding edges, its shadow): a surface step joins at once; a step up
    // to one per missing pixel is only a weak link, which may be a rim (one object) or an
    // occluding edge (two), for the object stage to judge by the tops' heights.
    auto bridge = [&](std::uint32_t p, std::uint32_t j, std::uint32_t gap) {
      if (state_[j] != kCandidate) return;
      const double step = std::abs(d[j] - z);
      if (step <= t) {
        unite(p, j);
      } else if (step <= t * (gap + 1)) {
        seg_.weak_links.emplace_back(p, j);
      }
    };
    for (std::uint32_t gap = 1; gap <= kBridgePixels && gap < u && d[i - gap] == 0.0; ++gap) {
      const std::uint32_t j = i - gap - 1;
      if (d[j] != 0.0) {
        bridge(i, j, gap);
        break;
      }
    }
    for (std::uint32_t gap = 1; gap <= kBridgePixels && (gap + 1) * w <= i && d[i - gap * w] == 0.0;
         ++gap) {
      const std::uint32_t j = i - (gap + 1) * w;
      if (d[j] != 0.0) {
        bridge(i, j, gap);
        break;
      }
    }
  }
}

std::uint32_t DepthSegmenter::findComponent(std::uint32_t c) {
  while (comp_parent_[c] != c) {
    comp_parent_[c] = comp_parent_[comp_parent_[c]];
    c = comp_parent_[c];
  }
  return c;
}

void DepthSegmenter::project(const DepthImage& depth, const Plane& plane) {
  const size_t n = seg_.pixel.size();
  seg_.foot_x.resize(n);
  seg_.foot_z.resize(n);
  comp_of_.resize(n);
  comp_size_.clear();
  for (std::uint32_t i : seg_.pixel) component_[i] = -1;
  const Eigen::Vector2d roi_min = options_.roi_min, roi_max = options_.roi_max;
  for (size_t k = 0; k < n; ++k) {
    const std::uint32_t i = seg_.pixel[k];
    const std::uint32_t root = find(i);
    if (component_[root] < 0) {
      component_[root] = static_cast<std::int32_t>(comp_size_.size());
      comp_size_.push_back(0);
    }
    // Dropped onto the table along its normal.
    const Eigen::Vector3d q =
        rays_.point(i, depth.depth[i]) - static_cast<double>(seg_.height[k]) * plane.normal;
    seg_.foot_x[k] = q.x();
    seg_.foot_z[k] = q.z();
    if (q.x() < roi_min.x() || q.x() > roi_max.x() || q.z() < roi_min.y() || q.z() > roi_max.y()) {
      comp_of_[k] = -1;
      continue;
    }
    comp_of_[k] = component_[root];
    ++comp_size_[static_cast<size_t>(component_[root])];
  }
  seg_.rejected_clusters = 0;
  for (std::uint32_t size : comp_size_)
    seg_.rejected_clusters += (size > 0 && size < kSpecklePixels) ? 1 : 0;
  seg_.in_band = 0;
  for (size_t k = 0; k < n; ++k) {
    if (comp_of_[k] >= 0 && comp_size_[static_cast<size_t>(comp_of_[k])] < kSpecklePixels) {
      comp_of_[k] = -1;
    }
    seg_.in_band += comp_of_[k] >= 0 ? 1 : 0;
  }
}

void DepthSegmenter::merge() {
  const size_t n = seg_.pixel.size();
  const size_t comps = comp_size_.size();
  comp_parent_.resize(comps);
  for (size_t c = 0; c < comps; ++c) comp_parent_[c] = static_cast<std::uint32_t>(c);
  double x0 = std::numeric_limits<double>::infinity(), z0 = x0, x1 = -x0, z1 = -x0;
  for (size_t k = 0; k < n; ++k) {
    if (comp_of_[k] < 0) continue;
    x0 = std::min(x0, seg_.foot_x[k]);
    x1 = std::max(x1, seg_.foot_x[k]);
    z0 = std::min(z0, seg_.foot_z[k]);
    z1 = std::max(z1, seg_.foot_z[k]);
  }
  if (x0 <= x1) {
    double cell = options_.cell_size;
    const double area = (x1 - x0 + cell) * (z1 - z0 + cell);
    if (area / (cell * cell) > kMaxGridCells) cell = std::sqrt(area / kMaxGridCells);
    const auto nx = static_cast<size_t>((x1 - x0) / cell) + 1;
    const auto nz = static_cast<size_t>((z1 - z0) / cell) + 1;
    grid_.assign(nx * nz, -1);
    auto unite = [&](std::int32_t a, std::int32_t b) {
      const std::uint32_t ra = findComponent(static_cast<std::uint32_t>(a));
      const std::uint32_t rb = findComponent(static_cast<std::uint32_t>(b));
      if (ra != rb) comp_parent_[std::max(ra, rb)] = std::min(ra, rb);
    };
    for (size_t k = 0; k < n; ++k) {
      if (comp_of_[k] < 0) continue;
      const auto ix = static_cast<size_t>((seg_.foot_x[k] - x0) / cell);
      const auto iz = static_cast<size_t>((seg_.foot_z[k] - z0) / cell);
      std::int32_t& g = grid_[ix * nz + iz];
      if (g < 0) {
        g = comp_of_[k];
      } else if (g != comp_of_[k]) {
        unite(g, comp_of_[k]);
      }
    }
    // 8-connected cells: the four forward neighbours of each, the others see it as theirs.
    for (size_t ix = 0; ix < nx; ++ix) {
      for (size_t iz = 0; iz < nz; ++iz) {
        const std::int32_t a = grid_[ix * nz + iz];
        if (a < 0) continue;
        if (iz + 1 < nz && grid_[ix * nz + iz + 1] >= 0) unite(a, grid_[ix * nz + iz + 1]);
        if (ix + 1 < nx) {
          const size_t next = (ix + 1) * nz + iz;
          if (grid_[next] >= 0) unite(a, grid_[next]);
          if (iz > 0 && grid_[next - 1] >= 0) unite(a, grid_[next - 1]);
          if (iz + 1 < nz && grid_[next + 1] >= 0) unite(a, grid_[next + 1]);
        }
      }
    }
  }
  // Dense object ids in order of first appearance, then a counting sort of the candidates.
  object_of_.assign(comps, -1);
  seg_.objects = 0;
  std::vector<std::uint32_t>& offsets = seg_.offsets;
  offsets.assign(1, 0);
  for (size_t k = 0; k < n; ++k) {
    if (comp_of_[k] < 0) continue;
    const std::uint32_t root = findComponent(static_cast<std::uint32_t>(comp_of_[k]));
    if (object_of_[root] < 0) {
      object_of_[root] = seg_.objects++;
      offsets.push_back(0);
    }
    comp_of_[k] = object_of_[root];
    ++offsets[static_cast<size_t>(comp_of_[k]) + 1];
  }
  for (size_t o = 1; o < offsets.size(); ++o) offsets[o] += offsets[o - 1];
  seg_.order.resize(offsets.back());
  std::vector<std::uint32_t>& fill = comp_size_;  // reused as the write cursor per object
  fill.assign(offsets.begin(), offsets.end() - 1);
  for (size_t k = 0; k < n; ++k) {
    if (comp_of_[k] < 0) continue;
    seg_.order[fill[static_cast<size_t>(comp_of_[k])]++] = static_cast<std::uint32_t>(k);
  }
}

}  // namespace cgrasp::perception
