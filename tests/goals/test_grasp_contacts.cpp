// Contact detection (goals/GraspContacts.h) against geometry worked out by hand, and
// the force-closure verdict on real OctArm grasps.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "GraspCheck.h"
#include "cgrasp/goals/ForceClosure.h"
#include "cgrasp/goals/GraspCases.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/kinematics/PlanarKinematics.h"

using namespace cgrasp;
using V = Eigen::Vector2d;
using cgrasp::test::kPi;

namespace {

std::vector<GraspContact> ofSection(const std::vector<GraspContact>& all, int section) {
  std::vector<GraspContact> out;
  for (const auto& c : all)
    if (c.section == section) out.push_back(c);
  return out;
}

}  // namespace

TEST_CASE("contacts: a straight section tangent to a disc") {
  const Arm arm = loadArm("octarm");
  const double r1 = arm.section(0).radius;
  const Configuration q{{0.0, 0.0, 0.0}, {0.40, 0.30, 0.40}};  // straight up +z
  const double R = 0.05, z0 = 0.2;
  // The disc touches section 1's tube (the line x = r1) at (r1, z0).
  const SceneObject disc = SceneObject::makeCircle("disc", V(r1 + R, z0), R);
  ContactOptions options;
  options.sample_spacing = 5e-4;
  options.contact_spacing = 1e-3;
  options.max_arc_contacts = 1000;
  const auto contacts = graspContacts(arm, q, disc, options);
  REQUIRE(!contacts.empty());
  const GraspContact* closest = nullptr;
  for (const auto& c : contacts) {
    CHECK(c.section == 0);
    CHECK(c.depth <= 1e-12);  // nowhere does the tube press in
    CHECK(c.depth >= -options.contact_tolerance - 1e-12);
    CHECK((c.point - disc.center).norm() == Approx(R));
    if (!closest || (c.point - V(r1, z0)).norm() < (closest->point - V(r1, z0)).norm())
      closest = &c;
  }
  CHECK((closest->point - V(r1, z0)).norm() < 1e-3);
  CHECK(closest->normal.x() == Approx(1.0).margin(0.02));
  CHECK(closest->depth == Approx(0.0).margin(1e-5));
  // The tube is within the tolerance t of the disc while |z - z0| <= sqrt((R+r+t)^2 -
  // (R+r)^2): the normals of the two ends of the arc of contact lean by atan of that.
  const double t = options.contact_tolerance;
  const double half =
      std::atan(std::sqrt(std::pow(R + r1 + t, 2) - std::pow(R + r1, 2)) / (R + r1));
  CHECK(2 * kPi - largestNormalGap(contacts) == Approx(2 * half).margin(0.01));
}

TEST_CASE("contacts: a section lying on a circle round a disc touches along its whole arc") {
  const Arm arm = loadArm("octarm");
  const double r3 = arm.section(2).radius;
  const double R = 0.1, k3 = 1.0 / (R + r3);
  const Configuration q{{0.0, 3.5, k3}, {0.30, 0.30, 0.45}};
  const auto tips = planarTips(q);
  const V centre = test::centreOf(tips[2], k3);
  const SceneObject disc = SceneObject::makeCircle("disc", centre, R);
  const ContactOptions options;
  const auto contacts = ofSection(graspContacts(arm, q, disc, options), 2);
  REQUIRE(contacts.size() >= 3);
  for (const auto& c : contacts) CHECK(std::abs(c.depth) < 1e-9);
  // The contact arc is the section's own arc, k3 s3, both ends included.
  CHECK(2 * kPi - largestNormalGap(contacts) == Approx(k3 * q.length[2]).margin(1e-9));
  // Thinned to about contact_spacing apart, then (this arc is 36 cm) to the cap's worth
  // spread evenly from end to end: not one per sample.
  const double arc = k3 * q.length[2] * R;
  REQUIRE(arc / options.contact_spacing > options.max_arc_contacts);
  CHECK(contacts.size() == static_cast<size_t>(options.max_arc_contacts));
  const double even = 2 * R * std::sin(0.5 * arc / R / (options.max_arc_contacts - 1));
  for (size_t i = 1; i < contacts.size(); ++i) {
    const double gap = (contacts[i].point - contacts[i - 1].point).norm();
    CHECK(gap == Approx(even).margin(2 * options.sample_spacing));
  }
  // Without the cap: about contact_spacing apart (up to a sample step).
  ContactOptions fine = options;
  fine.max_arc_contacts = 1000;
  const auto dense = ofSection(graspContacts(arm, q, disc, fine), 2);
  CHECK(dense.size() <= static_cast<size_t>(arc / fine.contact_spacing) + 2);
  CHECK(2 * kPi - largestNormalGap(dense) == Approx(k3 * q.length[2]).margin(1e-9));
  for (size_t i = 1; i + 1 < dense.size(); ++i) {
    const double gap = (dense[i].point - dense[i - 1].point).norm();
    CHECK(gap >= fine.contact_spacing - 1e-12);
    CHECK(gap <= fine.contact_spacing + fine.sample_spacing);
  }
}

TEST_CASE("contacts: a polygon vertex against the round tube") {
  const Arm arm = loadArm("octarm");
  const double r1 = arm.section(0).radius;
  const Configuration q{{0.0, 0.0, 0.0}, {0.40, 0.30, 0.40}};
  // A triangle whose vertex (r1 + 0.001, 0.2) is 1 mm short of the tube.
  const SceneObject tri =
      SceneObject::makePolygon("tri", {V(r1 + 0.001, 0.2), V(r1 + 0.1, 0.15), V(r1 + 0.1, 0.25)});
  ContactOptions options;
  options.sample_spacing = 5e-4;
  const auto contacts = graspContacts(arm, q, tri, options);
  REQUIRE(contacts.size() >= 2);
  double deepest = -1.0;
  for (const auto& c : contacts) {
    CHECK((c.point - tri.polygon[0]).norm() < 1e-12);  // the vertex every time
    deepest = std::max(deepest, c.depth);
  }
  CHECK(deepest == Approx(-0.001).margin(1e-6));
  // The normals turn with the tube as it passes the vertex (from backbone to vertex):
  // within the tolerance t while the backbone is within r1 + t of the vertex.
  const double t = options.contact_tolerance, d = r1 + 0.001;
  const double half = std::atan(std::sqrt(std::pow(r1 + t, 2) - d * d) / d);
  CHECK(2 * kPi - largestNormalGap(contacts) == Approx(2 * half).margin(0.01));
}

TEST_CASE("force closure: real OctArm grasps of a cylinder") {
  const Arm arm = loadArm("octarm");
  const double r3 = arm.section(2).radius;
  const SceneObject can = SceneObject::makeCircle("can", V(-0.2, 0.5), 0.11);
  GraspOptions options;
  options.wrap = 1.2;
  const GraspSet set = solveGrasps(arm, ObjectCircle{can.center, can.radius + r3}, options);
  int checked = 0;
  for (const auto& report : set.cases) {
    for (const auto& family : report.families) {
      const GraspConfiguration g = family->representative();
      const GraspQuality quality = evaluateGrasp(arm, g.q, can, 0.0);
      CHECK(quality.force_closure);
      CHECK(quality.quality > 0.0);
      CHECK(quality.enclosure);
      CHECK(quality.contact_arc >= 1.2 * kPi - 1e-6);
      // The wrapping section lies on the grown circle: it touches without pressing in
      // (other sections may cross the disc: collision checking decides, CONVENTIONS §4).
      for (const auto& c : quality.contacts) {
        INFO("section " << c.section << " depth " << c.depth);
        if (c.section == 2) CHECK(std::abs(c.depth) < 1e-6);
      }
      ++checked;
    }
  }
  CHECK(checked > 0);
}

TEST_CASE("force closure: no friction never lifts") {
  const Arm arm = loadArm("octarm");
  const double r3 = arm.section(2).radius;
  SceneObject can = SceneObject::makeCircle("can", V(-0.2, 0.5), 0.11);
  can.friction = 0.0;
  GraspOptions options;
  options.wrap = 1.2;
  const GraspSet set = solveGrasps(arm, ObjectCircle{can.center, can.radius + r3}, options);
  REQUIRE(set.anyFeasible());
  for (const auto& report : set.cases) {
    for (const auto& family : report.families) {
      const GraspQuality q = evaluateGrasp(arm, family->representative().q, can, 0.0);
      CHECK_FALSE(q.force_closure);
      CHECK(q.quality == 0.0);
    }
  }
}
