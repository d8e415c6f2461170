#include <catch2/catch.hpp>
#include <random>

#include "RandomScenes.h"
#include "cgrasp/kinematics/PlanarKinematics.h"
#include "cgrasp/validity/ArcCapsules.h"
#include "cgrasp/validity/ConvexDecomposition.h"
#include "cgrasp/validity/ExactPlanarChecker.h"
#include "cgrasp/validity/PlanarGeometry.h"

using namespace cgrasp;
using cgrasp::test::uniform;

namespace {

// Dense samples of an arc through the kinematics' own `advance`, not PlanarGeometry.
std::vector<Eigen::Vector2d> sampleArc(const Eigen::Vector2d& p, double psi, double kappa, double s,
                                       int n) {
  std::vector<Eigen::Vector2d> out;
  PlanarPose base;
  base.point = p;
  base.heading = psi;
  for (int k = 0; k <= n; ++k) out.push_back(advance(base, kappa, s * k / n).point);
  return out;
}

double pointSegment(const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double t = std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (q - (a + t * d)).norm();
}

double randomKappa(std::mt19937& rng) {
  const double roll = uniform(rng, 0.0, 1.0);
  if (roll < 0.1) return 0.0;
  if (roll < 0.2) return uniform(rng, -1e-7, 1e-7);
  return uniform(rng, -15.0, 15.0);
}

}  // namespace

TEST_CASE("arc to point distance matches dense sampling, straight arcs included") {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 3000; ++trial) {
    const Eigen::Vector2d p(uniform(rng, -1, 1), uniform(rng, -1, 1));
    const double psi = uniform(rng, -4, 4), kappa = randomKappa(rng), s = uniform(rng, 0.05, 1.2);
    const Arc arc = Arc::fromHeading(p, psi, kappa, s);
    const Eigen::Vector2d q(uniform(rng, -1.5, 1.5), uniform(rng, -1.5, 1.5));
    const int n = 20000;
    const auto pts = sampleArc(p, psi, kappa, s, n);
    double brute = 1e300;
    for (const auto& x : pts) brute = std::min(brute, (x - q).norm());
    const double exact = distance(arc, q);
    INFO("trial " << trial << " kappa " << kappa << " s " << s);
    REQUIRE(exact <= brute + 1e-12);
    // Between samples the true minimum lies within half a spacing of a sample.
    REQUIRE(exact >= brute - 0.5 * s / n - 1e-12);
    REQUIRE((arc.end() - pts.back()).norm() < 1e-12);
  }
}

TEST_CASE("arc to segment and arc to arc distances match dense sampling") {
  std::mt19937 rng(2);
  int crossings = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Eigen::Vector2d p(uniform(rng, -0.3, 0.3), uniform(rng, -0.3, 0.3));
    const double psi = uniform(rng, -4, 4), kappa = randomKappa(rng), s = uniform(rng, 0.05, 1.0);
    const Arc a = Arc::fromHeading(p, psi, kappa, s);
    const Eigen::Vector2d p2(uniform(rng, -0.5, 0.5), uniform(rng, -0.5, 0.5));
    const double psi2 = uniform(rng, -4, 4), s2 = uniform(rng, 0.05, 1.0);
    const double kappa2 = trial % 2 ? 0.0 : randomKappa(rng);
    const Arc b = Arc::fromHeading(p2, psi2, kappa2, s2);
    const int n = 600;
    const auto pa = sampleArc(p, psi, kappa, s, n);
    const auto pb = sampleArc(p2, psi2, kappa2, s2, n);
    double brute = 1e300;
    // Sample a against the sampled b, refined by exact point-to-segment distances to b's
    // chords when b is straight (then the brute force is exact in b).
    for (const auto& x : pa) {
      if (kappa2 == 0.0) {
        brute = std::min(brute, pointSegment(x, pb.front(), pb.back()));
      } else {
        for (const auto& y : pb) brute = std::min(brute, (x - y).norm());
      }
    }
    const double exact = distance(a, b);
    const double spacing = 0.5 * (s / n + (kappa2 == 0.0 ? 0.0 : s2 / n));
    INFO("trial " << trial << " kappa " << kappa << " kappa2 " << kappa2);
    REQUIRE(exact <= brute + 1e-12);
    REQUIRE(exact >= brute - spacing - 1e-12);
    REQUIRE(std::abs(distance(b, a) - exact) <= spacing + 1e-12);
    if (exact < 1e-9) ++crossings;
  }
  // The sample must exercise crossings, where the distance is 0 inside both arcs.
  REQUIRE(crossings > 20);
}

TEST_CASE("crossing straight segments and a straight arc through a polygon are caught") {
  const Arc a = Arc::segment({-1, 0}, {1, 0});
  const Arc b = Arc::segment({0, -1}, {0, 1});
  REQUIRE(distance(a, b) < 1e-15);
  const Arc c = Arc::fromHeading({0.3, -1}, 0.0, 0.0, 2.0);  // straight, heading +z
  REQUIRE(distance(a, c) < 1e-15);
  const Arc near = Arc::fromHeading({0.3, -1}, 0.0, 1e-12, 0.9);
  REQUIRE(distance(a, near) == Approx(0.1).margin(1e-9));
}

TEST_CASE("the exact checker's object distances match dense sampling of the backbone") {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 60; ++trial) {
    const Scene scene = test::randomScene(rng);
    const ExactPlanarChecker checker(scene);
    const Configuration q = test::randomConfiguration(scene.arm, rng);
    const auto tips = planarTips(q);
    for (int i = 0; i < 3; ++i) {
      const Arc arc =
          Arc::fromHeading(tips[static_cast<size_t>(i)].point, tips[static_cast<size_t>(i)].heading,
                           q.kappa[i], q.length[i]);
      const int n = 4000;
      const auto pts = sampleArc(tips[static_cast<size_t>(i)].point,
                                 tips[static_cast<size_t>(i)].heading, q.kappa[i], q.length[i], n);
      for (size_t k = 0; k < scene.objects.size(); ++k) {
        const SceneObject& o = scene.objects[k];
        double brute = 1e300;
        for (const auto& x : pts) {
          double d = 0.0;
          if (o.kind == SceneObject::Kind::Circle) {
            d = std::max(0.0, (x - o.center).norm() - o.radius);
          } else {
            const auto v = o.outline();
            bool inside = false;
            for (size_t a = 0, b = v.size() - 1; a < v.size(); b = a++) {
              if ((v[a].y() > x.y()) != (v[b].y() > x.y()) &&
                  x.x() < (v[b].x() - v[a].x()) * (x.y() - v[a].y()) / (v[b].y() - v[a].y()) +
                              v[a].x()) {
                inside = !inside;
              }
            }
            d = 1e300;
            for (size_t a = 0; a < v.size(); ++a) {
              d = std::min(d, pointSegment(x, v[a], v[(a + 1) % v.size()]));
            }
            if (inside) d = 0.0;
          }
          brute = std::min(brute, d);
        }
        const double exact = checker.objectDistance(arc, static_cast<int>(k));
        INFO("trial " << trial << " section " << i << " object " << o.id);
        REQUIRE(exact <= brute + 1e-12);
        REQUIRE(exact >= brute - 0.5 * q.length[i] / n - 1e-12);
      }
    }
  }
}

TEST_CASE("chord capsules contain the tube and exceed it by at most the excess") {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 500; ++trial) {
    const double kappa = randomKappa(rng), s = uniform(rng, 0.1, 0.6);
    const double e = trial % 2 ? 1e-3 : 5e-3;
    PlanarPose base;
    base.point = {uniform(rng, -1, 1), uniform(rng, -1, 1)};
    base.heading = uniform(rng, -3, 3);
    ChordCapsule caps[kMaxCapsulesPerSection];
    const int n = coverSection(base, kappa, s, e, caps);
    REQUIRE(n == capsuleCount(kappa, s, e));
    if (std::abs(kappa) * s < 1e-6) REQUIRE(n == 1);
    const auto pts = sampleArc(base.point, base.heading, kappa, s, 3000);
    // Every backbone point lies within its capsule's sagitta of a chord ...
    for (const auto& x : pts) {
      double best = 1e300;
      for (int k = 0; k < n; ++k) {
        best = std::min(best, pointSegment(x, caps[k].a, caps[k].b) - caps[k].sagitta);
      }
      REQUIRE(best <= 1e-12);
    }
    // ... and twice the sagitta (the excess) stays within e.
    REQUIRE(2.0 * caps[0].sagitta <= e * (1 + 1e-12));
    REQUIRE((caps[n - 1].b - pts.back()).norm() < 1e-9);
  }
  // The OctArm's tightest tip section needs about two dozen capsules at 1 mm.
  REQUIRE(capsuleCount(8.08, 0.535, 1e-3) >= 15);
  REQUIRE(capsuleCount(8.08, 0.535, 1e-3) <= 30);
}

TEST_CASE("convex decomposition covers a non-convex polygon with convex parts") {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    auto poly = test::randomStar(rng, {0, 0}, 5 + trial % 9, 0.02, 0.2);
    const SceneObject o = SceneObject::makePolygon("p", poly);
    const auto ccw = o.outline();
    const auto parts = convexDecomposition(ccw);
    double area = 0.0, total = 0.0;
    for (size_t i = 0; i < ccw.size(); ++i) {
      const auto& a = ccw[i];
      const auto& b = ccw[(i + 1) % ccw.size()];
      total += 0.5 * (a.x() * b.y() - b.x() * a.y());
    }
    for (const auto& part : parts) {
      REQUIRE(part.size() >= 3);
      for (size_t i = 0; i < part.size(); ++i) {
        const auto& a = part[i];
        const auto& b = part[(i + 1) % part.size()];
        const auto& c = part[(i + 2) % part.size()];
        REQUIRE(((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x()) >= -1e-15);
        area += 0.5 * (a.x() * b.y() - b.x() * a.y());
      }
    }
    REQUIRE(area == Approx(total).epsilon(1e-9));
    REQUIRE(parts.size() <= ccw.size() - 2);
  }
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  REQUIRE(convexDecomposition(square).size() == 1);
  const std::vector<Eigen::Vector2d> ell = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  REQUIRE(convexDecomposition(ell).size() == 2);
}

TEST_CASE("the exact checker's fast tests agree with the reference arc distances") {
  // Reference: PlanarGeometry's distance(arc, point) and distance(arc, segment), which the
  // checker's boolean tests and its trig-free distances do not use. Both must agree on
  // every configuration (straight and nearly straight sections included), on collides and
  // on margins, also for configurations near contact.
  std::mt19937 rng(11);
  int colliding = 0, near_contact = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Scene scene = test::randomScene(rng);
    const ExactPlanarChecker checker(scene);
    const int target = scene.targetIndex();
    for (int k = 0; k < 50; ++k) {
      const Configuration q = test::randomConfiguration(scene.arm, rng);
      const auto tips = planarTips(q);
      Arc arcs[3];
      for (int i = 0; i < 3; ++i) {
        arcs[i] = Arc::fromHeading(tips[static_cast<size_t>(i)].point,
                                   tips[static_cast<size_t>(i)].heading, q.kappa[i], q.length[i]);
      }
      Margins ref{1e300, 1e300, 1e300};
      for (size_t o = 0; o < scene.objects.size(); ++o) {
        const SceneObject& obj = scene.objects[o];
        for (int i = 0; i < 3; ++i) {
          double d = 0.0;
          if (obj.kind == SceneObject::Kind::Circle) {
            d = std::max(0.0, distance(arcs[i], obj.center) - obj.radius);
          } else {
            const auto v = obj.outline();
            bool inside = false;
            const Eigen::Vector2d x = arcs[i].start;
            for (size_t a = 0, b = v.size() - 1; a < v.size(); b = a++) {
              if ((v[a].y() > x.y()) != (v[b].y() > x.y()) &&
                  x.x() < (v[b].x() - v[a].x()) * (x.y() - v[a].y()) / (v[b].y() - v[a].y()) +
                              v[a].x()) {
                inside = !inside;
              }
            }
            d = 1e300;
            for (size_t a = 0; a < v.size(); ++a) {
              d = std::min(d, distance(arcs[i], Arc::segment(v[a], v[(a + 1) % v.size()])));
            }
            if (inside) d = 0.0;
          }
          const double r =
              scene.arm.section(i).radius - (static_cast<int>(o) == target ? scene.squeeze : 0.0);
          double& slot = static_cast<int>(o) == target ? ref.target : ref.objects;
          slot = std::min(slot, d - r);
        }
      }
      ref.self =
          distance(arcs[0], arcs[2]) - scene.arm.section(0).radius - scene.arm.section(2).radius;
      const Margins m = checker.margins(q);
      INFO("trial " << trial << " kappa " << q.kappa.transpose() << " length "
                    << q.length.transpose());
      REQUIRE(m.objects == Approx(ref.objects).margin(1e-12));
      REQUIRE(m.target == Approx(ref.target).margin(1e-12));
      REQUIRE(m.self == Approx(ref.self).margin(1e-12));
      const double margin = ref.min();
      if (std::abs(margin) > 1e-9 + 1e-12) {
        REQUIRE(checker.collides(q) == (margin < -1e-9));
      }
      if (margin < -1e-9) ++colliding;
      if (std::abs(margin) < 5e-3) ++near_contact;
    }
  }
  REQUIRE(colliding > 2000);
  REQUIRE(near_contact > 100);
}
