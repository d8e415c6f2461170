#include "cgrasp/perception/DepthRenderer.h"

#include <cmath>
#include <random>
#include <sstream>

#include "cgrasp/common/InputError.h"
#include "cgrasp/kinematics/PlanarPrimitives.h"

namespace cgrasp::perception {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Even-odd test, so non-convex outlines render correctly too.
bool insidePolygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  bool inside = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

/// A prism prepared for ray casting.
struct Solid {
  bool circle = false;
  std::vector<Eigen::Vector2d> outline;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;
  double height = 0.0;
};

enum class Face { None, Table, Top, Side };

struct Hit {
  double t = kInf;
  Face face = Face::None;
  size_t object = 0;
};

/// Nearest hit along c + t d (t > 0) with one solid, updating `hit` when nearer.
void intersect(const Solid& s, size_t index, const Eigen::Vector3d& c, const Eigen::Vector3d& d,
               Hit* hit) {
  const Eigen::Vector2d c2(c.x(), c.z()), d2(d.x(), d.z());
  auto consider = [&](double t, Face face) {
    if (t > 0.0 && t < hit->t) *hit = Hit{t, face, index};
  };
  if (d.y() != 0.0) {
    const double t = (s.height - c.y()) / d.y();
    if (t > 0.0 && t < hit->t) {
      const Eigen::Vector2d p = c2 + t * d2;
      const bool in = s.circle ? (p - s.center).squaredNorm() <= s.radius * s.radius
                               : insidePolygon(s.outline, p);
      if (in) consider(t, Face::Top);
    }
  }
  auto onWall = [&](double t) {
    const double y = c.y() + t * d.y();
    return y >= 0.0 && y <= s.height;
  };
  if (s.circle) {
    const Eigen::Vector2d f = c2 - s.center;
    const double a = d2.squaredNorm(), b = 2.0 * f.dot(d2),
                 k = f.squaredNorm() - s.radius * s.radius;
    const double disc = b * b - 4.0 * a * k;
    if (a > 0.0 && disc >= 0.0) {
      const double root = std::sqrt(disc);
      for (double t : {(-b - root) / (2.0 * a), (-b + root) / (2.0 * a)}) {
        if (t > 0.0 && onWall(t)) {
          consider(t, Face::Side);
          break;
        }
      }
    }
    return;
  }
  for (size_t i = 0; i < s.outline.size(); ++i) {
    const Eigen::Vector2d& a = s.outline[i];
    const Eigen::Vector2d e = s.outline[(i + 1) % s.outline.size()] - a;
    const double denom = cross(d2, e);
    if (denom == 0.0) continue;
    const Eigen::Vector2d w = a - c2;
    const double t = cross(w, e) / denom;
    const double u = cross(w, d2) / denom;
    if (u >= 0.0 && u <= 1.0 && onWall(t)) consider(t, Face::Side);
  }
}

Solid prepare(const Prism& p, size_t index) {
  const std::string where = "prism " + std::to_string(index) + " ('" + p.footprint.id + "')";
  if (!(p.height > 0.0) || !std::isfinite(p.height)) {
    std::ostringstream os;
    os << where << ": height must be positive, got " << p.height;
    throw InputError(os.str());
  }
  Solid s;
  s.height = p.height;
  if (p.footprint.kind == SceneObject::Kind::Circle) {
    if (!(p.footprint.radius > 0.0)) throw InputError(where + ": radius must be positive");
    s.circle = true;
    s.center = p.footprint.center;
    s.radius = p.footprint.radius;
  } else {
    s.outline = p.footprint.outline();
    if (s.outline.size() < 3) throw InputError(where + ": outline needs at least 3 vertices");
  }
  return s;
}

/// Uniform in [0, 1) from the top 53 bits: the standard fixes mt19937_64's output, not the
/// distributions', so this keeps renders identical across standard libraries.
double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

}  // namespace

std::array<std::uint8_t, 3> objectColor(size_t index) {
  static const std::array<std::uint8_t, 3> palette[8] = {
      {{220, 40, 40}},  {{40, 90, 220}},  {{40, 180, 60}},   {{230, 170, 30}},
      {{150, 60, 200}}, {{30, 190, 190}}, {{230, 110, 160}}, {{120, 80, 40}}};
  return palette[index % 8];
}

std::vector<Prism> extrude(const std::vector<SceneObject>& objects, double height) {
  std::vector<Prism> out;
  out.reserve(objects.size());
  for (const SceneObject& o : objects) out.push_back(Prism{o, height});
  return out;
}

RenderedView renderView(const CameraModel& camera, const std::vector<Prism>& prisms,
                        const RenderOptions& o) {
  validateCamera(camera);
  if (!(o.noise_sigma >= 0.0) || !std::isfinite(o.noise_sigma)) {
    throw InputError("render options: noise_sigma must not be negative");
  }
  if (!(o.dropout >= 0.0 && o.dropout <= 1.0)) {
    throw InputError("render options: dropout must be in [0, 1]");
  }
  std::vector<Solid> solids;
  solids.reserve(prisms.size());
  for (size_t i = 0; i < prisms.size(); ++i) solids.push_back(prepare(prisms[i], i));

  RenderedView view{DepthImage(camera.width, camera.height), RgbImage(camera.width, camera.height)};
  std::mt19937_64 rng(o.seed);
  const Eigen::Vector3d& c = camera.translation;
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      // Camera-frame ray with z = 1, so the hit parameter t is the depth itself.
      const Eigen::Vector3d d = camera.rotation * camera.rayInCamera(u, v);
      Hit hit;
      if (d.y() < 0.0) {
        const double t = -c.y() / d.y();
        const Eigen::Vector2d p(c.x() + t * d.x(), c.z() + t * d.z());
        if (t > 0.0 && (p.array() >= o.table_min.array()).all() &&
            (p.array() <= o.table_max.array()).all()) {
          hit = Hit{t, Face::Table, 0};
        }
      }
      for (size_t k = 0; k < solids.size(); ++k) intersect(solids[k], k, c, d, &hit);
      // Draw the random numbers for every pixel so that one option does not shift the others.
      const double drop = uniform01(rng);
      const double u1 = uniform01(rng), u2 = uniform01(rng);
      if (hit.face == Face::None) continue;
      double depth = hit.t;
      if (o.noise_sigma > 0.0) {
        const double gauss =
            std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(6.283185307179586 * u2);
        depth += o.noise_sigma * gauss;
      }
      std::array<std::uint8_t, 3> colour = {{170, 170, 160}};
      if (hit.face != Face::Table) {
        colour = objectColor(hit.object);
        if (hit.face == Face::Side) {
          for (auto& ch : colour) ch = static_cast<std::uint8_t>(ch * 3 / 4);
        }
      }
      view.color.at(u, v) = colour;
      if (drop < o.dropout || depth < camera.min_depth || depth > camera.max_depth ||
          !(depth > 0.0)) {
        continue;
      }
      view.depth.at(u, v) = depth;
    }
  }
  return view;
}

DepthImage renderDepth(const CameraModel& camera, const std::vector<Prism>& prisms,
                       const RenderOptions& options) {
  return renderView(camera, prisms, options).depth;
}

}  // namespace cgrasp::perception
