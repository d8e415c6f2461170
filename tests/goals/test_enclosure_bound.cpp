// The enclosure bound (goals/EnclosureBound.h) against the full contact analysis: it may
// rule out only grasps whose contacts do not enclose the target, at the default and at a
// far denser backbone sampling, and it must rule out most of those that do not.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "GraspCheck.h"
#include "cgrasp/goals/EnclosureBound.h"
#include "cgrasp/goals/ForceClosure.h"
#include "cgrasp/goals/GraspCases.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/kinematics/PlanarKinematics.h"

using namespace cgrasp;
using V = Eigen::Vector2d;
using cgrasp::test::kPi;

namespace {

Configuration straightArm(double kappa3, double s3) {
  Configuration q(3);
  q.kappa << 0.0, 0.0, kappa3;
  q.length << 0.3, 0.3, s3;
  return q;
}

// Where the third section of straightArm wraps: its circle's centre.
V wrapCentre(double kappa3) {
  return V(0.0, 0.6) + normalAt(0.0) / kappa3;
}

// A star-shaped polygon round `c`: `n` vertices at radii drawn from [lo, hi] of `r`
// (non-convex when lo < 1), counter-clockwise.
std::vector<V> starPolygon(std::mt19937_64& rng, const V& c, double r, int n, double lo,
                           double hi) {
  std::uniform_real_distribution<double> radius(lo * r, hi * r), jitter(-0.3, 0.3);
  std::vector<V> v;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * (i + 0.5 + jitter(rng)) / n;
    v.push_back(c + radius(rng) * V(std::cos(a), std::sin(a)));
  }
  return v;
}

struct Tally {
  int cases = 0, enclosing = 0, open = 0, ruled_out = 0;
};

// The bound as the goal uses it, and a coarse one: arcs cut into chords that stray up to
// 2 cm from them (20 times the default), so that a slack the bound forgot would show.
EnclosureBoundOptions coarseBound() {
  EnclosureBoundOptions o;
  o.chord_sagitta = 2e-2;
  o.coarse_step = 3e-2;
  return o;
}

// The bound against the analysis at two samplings, for one configuration and target.
void check(const Arm& arm, const Configuration& q, const SceneObject& target, Tally* tally) {
  const ObjectFrame frame = objectFrame(target);
  ContactOptions dense;
  dense.sample_spacing = 2.5e-4;
  const bool ruled = enclosureRuledOut(arm, q, target, frame, ContactOptions{});
  const bool coarse_ruled =
      enclosureRuledOut(arm, q, target, frame, ContactOptions{}, coarseBound());
  const GraspQuality coarse = evaluateContacts(graspContacts(arm, q, target, frame), 0.8, frame);
  const GraspQuality fine =
      evaluateContacts(graspContacts(arm, q, target, frame, dense), 0.8, frame);
  ++tally->cases;
  tally->enclosing += coarse.enclosure ? 1 : 0;
  tally->open += coarse.enclosure ? 0 : 1;
  tally->ruled_out += ruled ? 1 : 0;
  if (ruled) {
    INFO("target " << target.id << " kappa " << q.kappa.transpose() << " length "
                   << q.length.transpose());
    CHECK_FALSE(coarse.enclosure);
    CHECK_FALSE(coarse.force_closure);
    CHECK_FALSE(fine.enclosure);
  }
  if (coarse_ruled) {
    INFO("coarse bound; target " << target.id << " kappa " << q.kappa.transpose() << " length "
                                 << q.length.transpose());
    CHECK_FALSE(coarse.enclosure);
    CHECK_FALSE(fine.enclosure);
  }
}

}  // namespace

TEST_CASE("enclosure bound: a section wrapped round a disc, short of and beyond half") {
  const Arm arm = loadArm("octarm");
  const double r3 = arm.section(2).radius;
  const double kappa3 = 1.0 / 0.08;
  const SceneObject disc = SceneObject::makeCircle("disc", wrapCentre(kappa3), 0.08 - r3);
  const ObjectFrame frame = objectFrame(disc);
  // 120 degrees of wrap: the normals span 120 degrees, far from enclosing.
  CHECK(enclosureRuledOut(arm, straightArm(kappa3, 0.08 * 2.0 * kPi / 3.0), disc, frame, {}));
  // 240 degrees: the contacts enclose, and the bound must not say otherwise.
  const Configuration around = straightArm(kappa3, 0.08 * 4.0 * kPi / 3.0);
  REQUIRE(evaluateGrasp(arm, around, disc, 0.0).enclosure);
  CHECK_FALSE(enclosureRuledOut(arm, around, disc, frame, {}));
}

TEST_CASE("enclosure bound: a box pressed on its side, round its corners and over its top") {
  const Arm arm = loadArm("octarm");
  const double kappa3 = 1.0 / 0.09;
  const V c = wrapCentre(kappa3);
  // A box beside the straight second section, which presses its left side and rolls
  // round both left corners (the lower one part way), and the wrap over its top: the
  // normals turn through about 146 degrees, short of enclosing. The bound's reach grows
  // with half its step: at 8 mm it no longer decides this case, at its 6 mm it does.
  const SceneObject box = SceneObject::makeBox("box", c + V(0.02, 0.0), V(0.1, 0.1), 0.0);
  const Configuration q = straightArm(kappa3, 0.09 * kPi * 1.1);
  const GraspQuality quality = evaluateGrasp(arm, q, box, 0.0);
  INFO("contact arc " << quality.contact_arc);
  REQUIRE_FALSE(quality.enclosure);
  CHECK(enclosureRuledOut(arm, q, box, objectFrame(box), {}));
}

TEST_CASE("enclosure bound: an outline with a needle vertex is left undecided") {
  // A triangle whose apex turns the outline by almost half a turn: its normals there span
  // nearly pi, which the bound does not collect, so it must not decide.
  const Arm arm = loadArm("octarm");
  const double kappa3 = 1.0 / 0.08;
  const V c = wrapCentre(kappa3);
  const SceneObject needle = SceneObject::makePolygon(
      "needle", {c + V(-0.05, -0.01), c + V(0.05, -0.01), c + V(-0.05, -0.01 + 1e-9)});
  const SceneObject box = SceneObject::makeBox("box", c, V(0.1, 0.02), 0.0);
  const Configuration q = straightArm(kappa3, 0.08 * 2.0 * kPi / 3.0);
  CHECK_FALSE(enclosureRuledOut(arm, q, needle, objectFrame(needle), {}));
  // The same wrap round an ordinary box nearby is decided.
  CHECK(enclosureRuledOut(arm, q, box, objectFrame(box), {}));
}

TEST_CASE("enclosure bound: never rules out an enclosing grasp (random wraps and targets)") {
  const Arm arm = loadArm("octarm");
  std::mt19937_64 rng(20261219);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Tally tally;
  const V centre(-0.25, 0.45);
  for (int t = 0; t < 96; ++t) {
    const double r = 0.05 + 0.1 * u(rng);
    SceneObject target;
    switch (t % 4) {
      case 0:
        target = SceneObject::makeCircle("circle", centre, r);
        break;
      case 1:
        target = SceneObject::makeBox("box", centre, V(1.4 * r, (0.6 + 0.8 * u(rng)) * r),
                                      2.0 * kPi * u(rng));
        break;
      case 2:
        target = SceneObject::makePolygon("convex", starPolygon(rng, centre, r, 7, 1.0, 1.0));
        break;
      default:
        target = SceneObject::makePolygon("star", starPolygon(rng, centre, r, 9, 0.55, 1.0));
        break;
    }
    const ObjectFrame frame = objectFrame(target);
    // Grasps that wrap the target's circle grown by the tube (every case, wraps from a
    // quarter turn to more than a whole one), and the same pressed in or held off.
    GraspOptions options;
    options.wrap = 0.4 + 1.4 * u(rng);
    const GraspSet set = solveGrasps(
        arm, ObjectCircle{frame.reference, frame.radius + arm.section(2).radius}, options);
    for (const auto& report : set.cases) {
      for (const auto& family : report.families) {
        GraspConfiguration g;
        for (int k = 0; k < 12; ++k) {
          if (!family->sample(rng, &g)) continue;
          check(arm, g.q, target, &tally);
          Configuration nudged = g.q;
          nudged.kappa[2] *= 1.0 + 0.08 * (u(rng) - 0.5);
          nudged.kappa[1] += 0.3 * (u(rng) - 0.5);
          check(arm, nudged, target, &tally);
        }
      }
    }
  }
  INFO("cases " << tally.cases << ", enclosing " << tally.enclosing << ", open " << tally.open
                << ", ruled out " << tally.ruled_out);
  // Both kinds occur, so the soundness checks above ran on each ...
  CHECK(tally.enclosing > 200);
  CHECK(tally.open > 200);
  // ... and the bound decides most of the open ones (what the goal's ratings save).
  CHECK(tally.ruled_out > tally.open / 2);
}

TEST_CASE("enclosure bound: wraps whose tube grazes each side at its threshold") {
  // Grasps wrapping a circle, and round its centre a polygon whose every side is tangent
  // to a circle inside the wrap's tube, each side a few millimetres nearer or farther
  // than where the tube starts to touch it (radius plus contact tolerance): which sides
  // are touched, and so whether the normals enclose, turns on the threshold.
  const Arm arm = loadArm("octarm");
  const double r3 = arm.section(2).radius;
  const double touch = r3 + ContactOptions{}.contact_tolerance;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Tally tally;
  const V centre(-0.25, 0.45);
  for (int t = 0; t < 80; ++t) {
    const double backbone = 0.09 + 0.08 * u(rng);  // radius the wrapping section lies on
    GraspOptions options;
    options.wrap = 0.4 + 1.0 * u(rng);
    const GraspSet set = solveGrasps(arm, ObjectCircle{centre, backbone}, options);
    // Sides tangent to circles of radius backbone - touch - gap, at random angles.
    const int sides = 5 + static_cast<int>(u(rng) * 5.0);
    std::vector<double> angles, distances;
    for (int k = 0; k < sides; ++k) {
      angles.push_back(2.0 * kPi * (k + 0.4 * u(rng)) / sides);
      distances.push_back(backbone - touch - (u(rng) - 0.6) * 1.2e-2);
    }
    std::vector<V> v;
    for (int k = 0; k < sides; ++k) {
      // Vertex between sides k and k + 1, where the lines x.n = d (about the centre) meet.
      const size_t i = static_cast<size_t>(k), j = static_cast<size_t>((k + 1) % sides);
      const V n0(std::cos(angles[i]), std::sin(angles[i]));
      const V n1(std::cos(angles[j]), std::sin(angles[j]));
      const double det = n0.x() * n1.y() - n0.y() * n1.x();
      v.push_back(centre + V((distances[i] * n1.y() - distances[j] * n0.y()) / det,
                             (n0.x() * distances[j] - n1.x() * distances[i]) / det));
    }
    const SceneObject target = SceneObject::makePolygon("grazed", v);
    for (const auto& report : set.cases) {
      for (const auto& family : report.families) {
        GraspConfiguration g;
        for (int k = 0; k < 8; ++k) {
          if (family->sample(rng, &g)) check(arm, g.q, target, &tally);
        }
      }
    }
  }
  INFO("cases " << tally.cases << ", enclosing " << tally.enclosing << ", open " << tally.open
                << ", ruled out " << tally.ruled_out);
  // Enclosing grasps at the threshold are what a misjudged bound would rule out.
  CHECK(tally.enclosing > 300);
  CHECK(tally.open > 20);
  CHECK(tally.ruled_out > 0);
}

TEST_CASE("enclosure bound: random arms beside random polygons, bent either way") {
  // Not grasps: any curvatures, so that outlines lie on the convex side of sections too,
  // where an arc bulges away from its chord and a bound that forgot that slack would miss
  // the sides it touches (the coarse bound's 2 cm chords make such a slip show).
  const Arm arm = loadArm("octarm");
  std::mt19937_64 rng(20261220);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Tally beside, through_or_round;  // the polygon off the backbone; the others
  for (int t = 0; t < 12000; ++t) {
    Configuration q(3);
    for (int i = 0; i < 3; ++i) {
      const SectionSpec& spec = arm.section(i);
      q.kappa[i] = (2.0 * u(rng) - 1.0) * 14.0;
      q.length[i] = spec.length.min + u(rng) * (spec.length.max - spec.length.min);
    }
    // A polygon a few centimetres off a backbone point of the second or third section, or
    // (every third) a large one that the backbone runs through, or (every seventh) one
    // round the arm's base, so that the backbone starts inside.
    const std::vector<PlanarPose> backbone = planarBackboneAtSpacing(q, 0.01);
    const size_t from = backbone.size() / 3;
    const V x = t % 7 == 0
                    ? V(0.0, 0.02)
                    : backbone[from + static_cast<size_t>(
                                          u(rng) * static_cast<double>(backbone.size() - from - 1))]
                          .point;
    const bool through = t % 3 == 0 || t % 7 == 0;
    const double r = through ? 0.1 + 0.1 * u(rng) : 0.02 + 0.06 * u(rng);
    const double away = through ? 0.3 * r * u(rng) : r + 0.02 + 0.04 * u(rng);
    const double direction = 2.0 * kPi * u(rng);
    const V c = x + away * V(std::cos(direction), std::sin(direction));
    std::vector<V> outline;
    const int n = 4 + static_cast<int>(u(rng) * 5.0);
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * kPi * (k + 0.3 * u(rng)) / n;
      outline.push_back(c + r * (0.7 + 0.3 * u(rng)) * V(std::cos(a), std::sin(a)));
    }
    const SceneObject target = SceneObject::makePolygon("random", outline);
    if (graspContacts(arm, q, target, objectFrame(target)).size() < 2) continue;
    check(arm, q, target, through ? &through_or_round : &beside);
  }
  INFO("beside: cases " << beside.cases << ", enclosing " << beside.enclosing << ", open "
                        << beside.open << ", ruled out " << beside.ruled_out);
  INFO("through or round the base: cases " << through_or_round.cases << ", enclosing "
                                           << through_or_round.enclosing << ", open "
                                           << through_or_round.open);
  CHECK(beside.enclosing > 500);
  CHECK(through_or_round.enclosing > 500);
  // Random arms often press into the outline, where the bound is undecided by design.
  CHECK(beside.ruled_out > beside.open / 3);
}

TEST_CASE("enclosure bound: a backbone that runs almost onto a side it came near is undecided") {
  // Sections 1 and 2 straight on one line, a side of a box slanting towards them: section 1
  // ends 5 mm from its line (within reach: the side is collected), section 2 ends 50 um from
  // it, on the same side. There the contact normal is a quotient of rounding errors, so the
  // bound must not decide, though the side's normal alone leaves the widest gap.
  const Arm arm = loadArm("octarm");
  Configuration q(3);
  q.kappa << 0.0, 0.0, -10.0;  // section 3 turns away from the side
  q.length << 0.3, 0.3, 0.1;
  PlanarPose tips[4];
  planarTips(q, tips);
  const V u = (tips[2].point - tips[0].point).normalized();
  const V n(-u.y(), u.x());
  const V from = tips[1].point + 5e-3 * n, to = tips[2].point + 5e-5 * n;
  const V along = (to - from).normalized();
  // The side runs on past section 2's end, where section 3 has turned away from it: only
  // this side comes that near.
  const V e0 = from - 0.1 * along, e1 = to + 0.02 * along;
  std::vector<V> box{e0, e1, e1 + 0.1 * n, e0 + 0.1 * n};
  const SceneObject target = SceneObject::makePolygon("box", box);
  const ObjectFrame frame = objectFrame(target);
  CHECK_FALSE(enclosureRuledOut(arm, q, target, frame, {}));
  // Held 1 cm off, the same side is collected and the bound decides: not enclosing.
  for (V& v : box) v += 1e-2 * n;
  const SceneObject off = SceneObject::makePolygon("box", box);
  CHECK(enclosureRuledOut(arm, q, off, objectFrame(off), {}));
}

TEST_CASE("enclosure bound: an outline of more than 64 sides decides as its disc does") {
  // The disc of the first test as a 96-gon (each side 0.05 mm inside the disc's outline):
  // the bound keeps more than 64 sides' flags, and decides both wraps as before.
  const Arm arm = loadArm("octarm");
  const double r3 = arm.section(2).radius;
  const double kappa3 = 1.0 / 0.08;
  const V c = wrapCentre(kappa3);
  std::vector<V> outline;
  for (int i = 0; i < 96; ++i) {
    const double a = 2.0 * kPi * i / 96;
    outline.push_back(c + (0.08 - r3) * V(std::cos(a), std::sin(a)));
  }
  const SceneObject polygon = SceneObject::makePolygon("96-gon", outline);
  const ObjectFrame frame = objectFrame(polygon);
  CHECK(enclosureRuledOut(arm, straightArm(kappa3, 0.08 * 2.0 * kPi / 3.0), polygon, frame, {}));
  const Configuration around = straightArm(kappa3, 0.08 * 4.0 * kPi / 3.0);
  REQUIRE(evaluateGrasp(arm, around, polygon, 0.0).enclosure);
  CHECK_FALSE(enclosureRuledOut(arm, around, polygon, frame, {}));
}
