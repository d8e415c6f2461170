// Force closure and the Ferrari-Canny measure (goals/ForceClosure.h), against independent
// references: textbook contact sets, a brute-force support-function minimum, and contact
// geometry worked out by hand.
#include <Eigen/Geometry>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "GraspCheck.h"
#include "cgrasp/goals/ForceClosure.h"
#include "cgrasp/goals/GraspCases.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/kinematics/PlanarKinematics.h"

using namespace cgrasp;
using V = Eigen::Vector2d;
using cgrasp::test::kPi;

namespace {

V unit(double a) {
  return {std::cos(a), std::sin(a)};
}

// Contacts on a disc at the given angles, normals towards the centre.
std::vector<GraspContact> discContacts(const V& c, double r, const std::vector<double>& angles) {
  std::vector<GraspContact> out;
  for (double a : angles) out.push_back({c + r * unit(a), -unit(a), 0, 0.0});
  return out;
}

// The wrenches written out here from the textbook formula (not contactWrenches).
std::vector<Eigen::Vector3d> referenceWrenches(const std::vector<GraspContact>& contacts, double mu,
                                               const V& o, double rho) {
  std::vector<Eigen::Vector3d> w;
  for (const auto& c : contacts) {
    for (double sign : {-1.0, 1.0}) {
      const V t(-c.normal.y(), c.normal.x());
      const V f = c.normal + sign * mu * t;
      const V r = c.point - o;
      w.emplace_back(f.x(), f.y(), (r.x() * f.y() - r.y() * f.x()) / rho);
    }
  }
  return w;
}

// min over many unit directions d of max_i d.w_i: for a hull that contains the origin,
// the distance from the origin to its boundary (an upper bound, tight as d gets dense);
// negative when the origin is outside.
double bruteForceEpsilon(const std::vector<Eigen::Vector3d>& w) {
  const int n = 60000;
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    // A Fibonacci sphere: evenly spread directions.
    const double z = 1.0 - 2.0 * (k + 0.5) / n;
    const double phi = k * kPi * (3.0 - std::sqrt(5.0));
    const Eigen::Vector3d d(std::sqrt(1 - z * z) * std::cos(phi),
                            std::sqrt(1 - z * z) * std::sin(phi), z);
    double h = -std::numeric_limits<double>::infinity();
    for (const auto& x : w) h = std::max(h, d.dot(x));
    best = std::min(best, h);
  }
  return best;
}

// The exact distance by brute force over the hull's facets: every plane through three
// wrenches with all the others on one side is a facet's plane; the origin is strictly
// inside iff it is strictly inside every such plane, at the nearest one's distance.
double bruteForceFacets(const std::vector<Eigen::Vector3d>& w) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < w.size(); ++i)
    for (size_t j = i + 1; j < w.size(); ++j)
      for (size_t k = j + 1; k < w.size(); ++k) {
        Eigen::Vector3d n = (w[j] - w[i]).cross(w[k] - w[i]);
        if (n.norm() < 1e-12) continue;
        n.normalize();
        double lo = 0.0, hi = 0.0;
        for (const auto& x : w) {
          lo = std::min(lo, n.dot(x - w[i]));
          hi = std::max(hi, n.dot(x - w[i]));
        }
        if (hi > 1e-12 && lo < -1e-12) continue;  // points on both sides: not a facet
        if (hi > 1e-12) n = -n;                   // outward: every point below the plane
        best = std::min(best, n.dot(w[i]));       // the origin's depth below it
      }
  return std::isfinite(best) ? best : 0.0;
}

}  // namespace

TEST_CASE("force closure: a disc held at three points 120 degrees apart") {
  const V c(0.1, 0.5);
  const ObjectFrame frame{c, 0.05};
  const auto contacts = discContacts(c, 0.05, {0.3, 0.3 + 2 * kPi / 3, 0.3 + 4 * kPi / 3});
  // Frictionless: every normal passes through the centre, no torque can be resisted.
  const GraspQuality frictionless = evaluateContacts(contacts, 0.0, frame);
  CHECK_FALSE(frictionless.force_closure);
  CHECK(frictionless.epsilon == 0.0);
  CHECK(frictionless.quality == 0.0);
  CHECK(frictionless.enclosure);  // the normals alone do span the plane
  const GraspQuality with_friction = evaluateContacts(contacts, 0.3, frame);
  CHECK(with_friction.force_closure);
  CHECK(with_friction.epsilon > 0.0);
  CHECK(with_friction.quality == with_friction.epsilon);
  CHECK(with_friction.contact_arc == Approx(4 * kPi / 3));
}

TEST_CASE("force closure: a square pushed at the middle of each side") {
  const V o(-0.2, 0.7);
  const double a = 0.04;  // half side
  std::vector<GraspContact> contacts;
  for (int k = 0; k < 4; ++k) {
    const V out = unit(k * kPi / 2);
    contacts.push_back({o + a * out, -out, 0, 0.0});
  }
  const ObjectFrame frame{o, a * std::sqrt(2.0)};
  const GraspQuality frictionless = evaluateContacts(contacts, 0.0, frame);
  CHECK(frictionless.enclosure);            // frictionless normals span the plane...
  CHECK_FALSE(frictionless.force_closure);  // ...but nothing resists a torque
  CHECK(frictionless.epsilon == 0.0);
  const GraspQuality rough = evaluateContacts(contacts, 0.5, frame);
  CHECK(rough.force_closure);
  CHECK(rough.epsilon > 0.0);
}

TEST_CASE("force closure: epsilon equals the brute-force support-function minimum") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(0.0, 2 * kPi), mu_of(0.1, 1.0);
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const V c(0.3, 0.6);
    const double r = 0.07;
    std::vector<double> angles;
    const int n = 3 + trial % 4;
    for (int k = 0; k < n; ++k) angles.push_back(angle(rng));
    auto contacts = discContacts(c, r, angles);
    // Tilt the normals so that torque arms are not all zero (a generic convex object).
    for (auto& contact : contacts) {
      const double tilt = 0.3 * (angle(rng) / kPi - 1.0);
      contact.normal = Eigen::Rotation2Dd(tilt) * contact.normal;
    }
    const double mu = mu_of(rng);
    const ObjectFrame frame{c, r};
    const double eps = ferrariCannyEpsilon(contactWrenches(contacts, mu, frame));
    const auto wrenches = referenceWrenches(contacts, mu, c, r);
    const double support = bruteForceEpsilon(wrenches);
    const double facets = bruteForceFacets(wrenches);
    if (facets > 1e-6) {
      ++inside;
      CHECK(eps == Approx(facets).margin(1e-9));
      // The support function's minimum over sampled directions only overestimates, by
      // about the largest wrench times the directions' spacing.
      CHECK(eps <= support + 1e-9);
      CHECK(eps >= support - 0.03);
    } else if (facets < -1e-6) {
      ++outside;
      CHECK(eps == 0.0);
      CHECK(support < 0.0);
    }
  }
  CHECK(inside >= 4);
  CHECK(outside >= 4);
}

TEST_CASE("force closure: degenerate wrench sets are simply not force closure") {
  CHECK(ferrariCannyEpsilon({}) == 0.0);
  CHECK(ferrariCannyEpsilon({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}}) == 0.0);
  // Coplanar, the origin inside the flat polygon: still not closure.
  CHECK(ferrariCannyEpsilon({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {1, 1, 0}}) == 0.0);
  // The unit octahedron: the origin at distance 1/sqrt(3) from every face.
  CHECK(
      ferrariCannyEpsilon({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}) ==
      Approx(1.0 / std::sqrt(3.0)));
  CHECK(largestNormalGap({}) == Approx(2 * kPi));
}

TEST_CASE("force closure: a one-sided wrap is not closure, whatever the friction") {
  const V c(0.0, 0.6);
  const ObjectFrame frame{c, 0.05};
  std::vector<double> quarter, third;
  for (int k = 0; k <= 9; ++k) quarter.push_back(k * (kPi / 2) / 9);
  for (int k = 0; k <= 12; ++k) third.push_back(k * (123.0 * kPi / 180) / 12);
  const GraspQuality q90 = evaluateContacts(discContacts(c, 0.05, quarter), 0.8, frame);
  CHECK_FALSE(q90.force_closure);
  CHECK_FALSE(q90.enclosure);
  CHECK(q90.contact_arc == Approx(kPi / 2));
  // 123 degrees with mu 0.8: the friction cones alone close the grasp in the plane, but
  // the normals leave an open side the squeeze pushes the object out of (as in physics).
  const GraspQuality q123 = evaluateContacts(discContacts(c, 0.05, third), 0.8, frame);
  CHECK(q123.epsilon > 0.0);
  CHECK_FALSE(q123.enclosure);
  CHECK_FALSE(q123.force_closure);
  CHECK(q123.quality == 0.0);
}

TEST_CASE("force closure: frictionless closure in the plane still cannot lift") {
  // A square of half side a: two pushes on the right side off its middle (torques +-d)
  // and one on the middle of each other side. The normals alone close it in the plane...
  const V o(0.0, 0.5);
  const double a = 0.05, d = 0.03;
  const std::vector<GraspContact> contacts = {{o + V(a, d), V(-1, 0), 0, 0.0},
                                              {o + V(a, -d), V(-1, 0), 0, 0.0},
                                              {o + V(-a, 0), V(1, 0), 0, 0.0},
                                              {o + V(0, a), V(0, -1), 0, 0.0},
                                              {o + V(0, -a), V(0, 1), 0, 0.0}};
  const ObjectFrame frame{o, a * std::sqrt(2.0)};
  const GraspQuality frictionless = evaluateContacts(contacts, 0.0, frame);
  CHECK(frictionless.epsilon > 0.0);
  CHECK(frictionless.enclosure);
  // ...but only friction carries the weight.
  CHECK_FALSE(frictionless.force_closure);
  CHECK(frictionless.quality == 0.0);
  CHECK(evaluateContacts(contacts, 0.2, frame).force_closure);
}
