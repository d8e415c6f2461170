#include "cgrasp/planners/GraspProblem.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "cgrasp/common/InputError.h"
#include "cgrasp/common/Stopwatch.h"
#include "cgrasp/goals/EnclosureBound.h"
#include "cgrasp/goals/ObjectCircle.h"
#include "cgrasp/validity/ExactPlanarChecker.h"
#include "cgrasp/validity/FclChecker.h"
#include "cgrasp/validity/PlanarGeometry.h"
#include "cgrasp/validity/StateValidity.h"

namespace cgrasp {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

ObjectCircle grown(const ObjectCircle& c, double offset) {
  return {c.center, c.radius + offset};
}
}  // namespace

GraspCircles graspCircles(const SceneObject& target, double offset) {
  GraspCircles out;
  if (target.kind == SceneObject::Kind::Circle) {
    out.enclosing = grown({target.center, target.radius}, offset);
    return out;  // a circle has no vertices, hence no tangent pairs
  }
  const std::vector<Eigen::Vector2d> outline = target.outline();
  out.enclosing = minimumEnclosingCircle(outline);
  out.pairs = tangentPairs(outline, out.enclosing);
  out.enclosing = grown(out.enclosing, offset);
  for (auto& pair : out.pairs) {
    pair.cir1 = grown(pair.cir1, offset);
    pair.cir2 = grown(pair.cir2, offset);
  }
  return out;
}

namespace {

bool sameRange(const Range& a, const Range& b) {
  return a.min == b.min && a.max == b.max;
}

bool sameArm(const Arm& a, const Arm& b) {
  if (a.name() != b.name() || a.sectionCount() != b.sectionCount()) return false;
  for (int i = 0; i < a.sectionCount(); ++i) {
    const SectionSpec &x = a.section(i), &y = b.section(i);
    if (!sameRange(x.kappa, y.kappa) || !sameRange(x.length, y.length) || x.radius != y.radius ||
        x.phi.has_value() != y.phi.has_value() || (x.phi && !sameRange(*x.phi, *y.phi)) ||
        x.coupled_limits != y.coupled_limits)
      return false;
  }
  return true;
}

bool sameObject(const SceneObject& a, const SceneObject& b) {
  return a.id == b.id && a.kind == b.kind && a.polygon == b.polygon && a.center == b.center &&
         a.radius == b.radius && a.size == b.size && a.yaw == b.yaw && a.height == b.height &&
         a.mass == b.mass && a.friction == b.friction;
}

// Every grasp of a circular target ends section tip - 1 on the grown circle, where section
// tip takes over and lies on it (CONVENTIONS.md §4). There the backbone of section tip - 1
// is r_tip - squeeze from the outline, so its tube presses r_(tip-1) - r_tip deeper than
// squeeze allows (§6). Where that is more than the checker forgives, no grasp can be
// valid: the reason, said before any grasp is sampled, or empty when the rule does not
// apply (a polygon touches its circle only at vertices; a spatial arm is left to sampling).
std::string junctionConflict(const Scene& scene, double forgiveness) {
  const Arm& arm = scene.arm;
  const int tip = arm.sectionCount() - 1;
  const SceneObject& target = scene.targetObject();
  if (target.kind != SceneObject::Kind::Circle || tip < 1 || arm.isSpatial()) return {};
  const double proximal = arm.section(tip - 1).radius, distal = arm.section(tip).radius;
  const double press = proximal - distal;
  // A micrometre above the validity tolerance: the grasp solver puts the junction on the
  // circle to far better than that.
  if (!(press > forgiveness + kContactTolerance + 1e-6)) return {};
  std::ostringstream why;
  why << "no grasping configuration of circular target '" << scene.target
      << "' can be valid: each ends section " << tip << " on the object circle where section "
      << tip + 1 << " begins its wrap, and section " << tip << "'s tube (radius " << proximal
      << " m) is thicker than section " << tip + 1 << "'s (" << distal << " m), so it presses "
      << press << " m further into the target than squeeze allows (CONVENTIONS.md §6)";
  return why.str();
}

Box2 boundsBox(const SceneObject& o) {
  const auto [lo, hi] = o.bounds();
  Box2 b;
  b.extend(lo);
  b.extend(hi);
  return b;
}
}  // namespace

GraspProblem::GraspProblem(Scene scene, const GraspProblemOptions& options)
    : scene_(std::move(scene)), options_(options) {
  validateScene(scene_);
  const Arm& arm = scene_.arm;
  const SceneObject& target = scene_.targetObject();

  Stopwatch stopwatch;
  const int tip = arm.sectionCount() - 1;
  circles_ = graspCircles(target, arm.section(tip).radius - scene_.squeeze);
  timings_.object_circles = stopwatch.seconds();

  stopwatch.restart();
  GraspOptions grasp = options.grasp;
  grasp.wrap = scene_.wrap;
  sets_.push_back(solveGrasps(arm, circles_.enclosing, grasp));
  for (size_t k = 0; k < circles_.pairs.size(); ++k) {
    sets_.push_back(solveGrasps(arm, circles_.pairs[k].cir1, circles_.pairs[k].cir2, grasp,
                                static_cast<int>(k)));
  }
  timings_.grasping_configurations = stopwatch.seconds();

  stopwatch.restart();
  space_ = std::make_shared<ContinuumStateSpace>(arm);
  setup_ = std::make_shared<og::SimpleSetup>(space_);
  installChecker();
  installStart();
  for (const auto& set : sets_) {
    for (const auto& report : set.cases) {
      for (const auto& family : report.families) analytic_count_ += family->empty() ? 0 : 1;
    }
  }
  bool any_analytic = false;
  for (const auto& set : sets_) any_analytic = any_analytic || set.anyFeasible();
  const std::string junction =
      any_analytic ? junctionConflict(scene_, checker_->targetForgiveness()) : std::string();
  if (!junction.empty()) {
    analytic_reason_ = junction;
  } else if (!any_analytic) {
    std::ostringstream why;
    why << "no grasping configuration reaches target '" << scene_.target << "':";
    for (const auto& set : sets_) {
      for (const auto& report : set.cases)
        why << " case " << report.grasp_case << ": " << report.reason << ";";
    }
    analytic_reason_ = why.str();
  } else {
    // Lazy: the goal's grasps are admitted (and rated) when a planner first needs them.
    GraspGoal::Options goal_options = goalOptions();
    goal_options.lazy = true;
    goal_ = std::make_shared<GraspGoal>(setup_->getSpaceInformation(), sets_, goal_options);
    setup_->setGoal(goal_);
  }
  timings_.problem_setup = stopwatch.seconds();
}

void GraspProblem::installChecker() {
  if (options_.checker == CheckerKind::Fcl) {
    checker_ = std::make_shared<FclChecker>(scene_, FclCheckerOptions{options_.capsule_excess});
  } else {
    checker_ = std::make_shared<ExactPlanarChecker>(scene_);
  }
  if (options_.count_checks) {
    counter_ = std::make_shared<CountingChecker>(checker_);
    checker_ = counter_;
  }
  const ob::SpaceInformationPtr& si = setup_->getSpaceInformation();
  setup_->setStateValidityChecker(std::make_shared<ContinuumValidityChecker>(si, checker_));
  CertifiedMotionOptions motion;
  motion.target_forgiveness =
      checker_->targetForgiveness() > 0.0
          ? std::min(motion.target_forgiveness, checker_->targetForgiveness())
          : motion.target_forgiveness;
  si->setMotionValidator(std::make_shared<CertifiedMotionValidator>(si, checker_, motion));
}

void GraspProblem::installStart() {
  ob::ScopedState<> start(space_);
  space_->setConfiguration(start.get(), scene_.start);
  setup_->clearStartStates();
  setup_->setStartState(start);
  start_valid_ = checker_->isValid(scene_.start);
  start_reason_.clear();
  if (!start_valid_) {
    Evaluation e;
    checker_->evaluate(scene_.start, &e);
    std::ostringstream why;
    why << "the start configuration is not valid (hits:";
    for (const auto& h : e.hitNames(scene_)) why << " " << h;
    why << ")";
    start_reason_ = why.str();
  }
}

GraspGoal::Options GraspProblem::goalOptions() const {
  // The goal keeps only grasping configurations the scene leaves free: the analysis
  // ignores other objects and whether other sections cross the target (CONVENTIONS §4).
  GraspGoal::Options goal_options = options_.goal;
  const CollisionCheckerPtr checker = checker_;
  goal_options.admit = [checker](const GraspConfiguration& g) { return checker->isValid(g.q); };
  goal_options.oversample = options_.candidates_per_family;
  // Rated against the target as the scene gives it (outline, friction, squeeze); only
  // the grasps a planner asks for are rated.
  ForceClosureOptions rating = options_.force_closure;
  rating.epsilon_only_if_needed = true;  // the goal needs the verdict and the quality only
  // evaluateGrasp's verdict and quality (squeeze only sets its within_squeeze), with the
  // target's frame found once.
  // A grasp the enclosure bound rules out gets the rating the analysis would give it
  // (not force closure, quality 0) for a fraction of the cost: proving that no grasp is
  // force closure rates every free one.
  const SceneObject target = scene_.targetObject();
  const ObjectFrame frame = objectFrame(target);
  EnclosureBoundOptions bound_options;
  bound_options.enclosure_margin = rating.enclosure_margin;
  auto bound =
      std::make_shared<const EnclosureBound>(target, frame, rating.contacts, bound_options);
  goal_options.rate = [arm = scene_.arm, target, frame, fc = rating,
                       bound](const GraspConfiguration& g) {
    if (!(target.friction > 0.0) || bound->ruledOut(arm, g.q)) return GraspRating{};
    const GraspQuality quality = evaluateContacts(
        graspContacts(arm, g.q, target, frame, fc.contacts), target.friction, frame, fc);
    return GraspRating{quality.force_closure, quality.quality};
  };
  return goal_options;
}

bool GraspProblem::feasible() const {
  return start_valid_ && goal_ != nullptr && goal_->anyMember();
}

const std::string& GraspProblem::reason() const {
  std::ostringstream why;
  why << start_reason_;
  if (!analytic_reason_.empty()) {
    if (!why.str().empty()) why << "; ";
    why << analytic_reason_;
  } else if (goal_ && !goal_->anyMember()) {
    if (!why.str().empty()) why << "; ";
    why << "every grasping configuration of target '" << scene_.target
        << "' collides with the scene" << blockingSummary();
  }
  reason_ = why.str();
  return reason_;
}

std::string GraspProblem::blockingSummary() const {
  // Only on the way to an infeasible verdict: one evaluation per slot.
  std::map<std::string, int> hits;
  for (size_t i = 0; i < goal_->slotCount(); ++i) {
    Evaluation e;
    checker_->evaluate(space_->configuration(goal_->slotState(i)), &e);
    for (const auto& name : e.hitNames(scene_)) ++hits[name];
  }
  if (hits.empty()) return {};
  std::vector<std::pair<std::string, int>> order(hits.begin(), hits.end());
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  constexpr size_t kNamed = 5;
  std::ostringstream out;
  out << " (its " << goal_->slotCount() << " spread configurations hit:";
  for (size_t k = 0; k < std::min(order.size(), kNamed); ++k)
    out << (k == 0 ? " " : ", ") << order[k].first << " " << order[k].second;
  if (order.size() > kNamed) out << " and " << order.size() - kNamed << " more";
  out << ")";
  return out.str();
}

GraspProblemUpdate GraspProblem::update(Scene scene) {
  Stopwatch stopwatch;
  validateScene(scene);
  GraspProblemUpdate report;
  const int old_target = scene_.targetIndex(), new_target = scene.targetIndex();
  if (!sameArm(scene.arm, scene_.arm) || scene.wrap != scene_.wrap ||
      scene.squeeze != scene_.squeeze || scene.target != scene_.target ||
      !sameObject(scene.objects[static_cast<size_t>(new_target)],
                  scene_.objects[static_cast<size_t>(old_target)])) {
    *this = GraspProblem(std::move(scene), options_);
    report.rebuilt = true;
    timings_.update = stopwatch.seconds();
    return report;
  }
  // Which outlines changed: their old and new boxes bound where verdicts may change.
  std::vector<Box2> changed;
  auto note = [&](const SceneObject& o) {
    changed.push_back(boundsBox(o));
    if (report.changed_objects.empty() || report.changed_objects.back() != o.id)
      report.changed_objects.push_back(o.id);
  };
  for (const auto& o : scene_.objects) {
    const int k = scene.objectIndex(o.id);
    if (k < 0 || !sameObject(o, scene.objects[static_cast<size_t>(k)])) note(o);
  }
  for (const auto& o : scene.objects) {
    const int k = scene_.objectIndex(o.id);
    if (k < 0 || !sameObject(o, scene_.objects[static_cast<size_t>(k)])) note(o);
  }
  report.start_changed = !sameConfiguration(scene.start, scene_.start);
  const bool table_changed = scene.table_friction != scene_.table_friction;
  scene_ = std::move(scene);
  if (!changed.empty() || table_changed) {
    installChecker();
    if (goal_) {
      GraspGoal::Options fresh = goalOptions();
      // A verdict holds when the grasp's tubes (backbone boxes grown by the largest tube
      // radius and a millimetre for FCL's capsules) stay clear of every changed box.
      double reach = 0.0;
      for (const auto& section : scene_.arm.sections()) reach = std::max(reach, section.radius);
      reach += options_.capsule_excess + 1e-3;
      const int n = scene_.arm.sectionCount();
      auto unchanged = [changed, reach, n](const GraspConfiguration& g) {
        if (g.q.sections() != n || n > 8) return false;
        Arc arcs[8];
        Box2 boxes[8];
        ExactPlanarChecker::sectionArcs(g.q, arcs, boxes);
        for (int i = 0; i < n; ++i) {
          const Box2 grown = boxes[i].inflated(reach);
          for (const Box2& b : changed) {
            if (grown.overlaps(b)) return false;
          }
        }
        return true;
      };
      using Predicate = std::function<bool(const GraspConfiguration&)>;
      goal_->readmit(fresh.admit, scene_.arm.isSpatial() ? Predicate{} : Predicate(unchanged));
    }
    installStart();
  } else if (report.start_changed) {
    installStart();
  }
  setup_->clear();
  timings_.update = stopwatch.seconds();
  return report;
}

void GraspProblem::setStart(const Configuration& start) {
  Scene next = scene_;
  next.start = start;
  update(std::move(next));
}

GraspProblemUpdate GraspProblem::moveObject(const std::string& id, const SceneObject& moved) {
  const int k = scene_.objectIndex(id);
  if (k < 0) throw InputError(scene_.source + ": objects: no object with id '" + id + "'");
  Scene next = scene_;
  next.objects[static_cast<size_t>(k)] = moved;
  next.objects[static_cast<size_t>(k)].id = id;
  return update(std::move(next));
}

std::vector<int> GraspProblem::freeCases() const {
  std::set<int> cases;
  if (goal_) {
    for (const auto& entry : goal_->entries()) cases.insert(entry.grasp.grasp_case);
  }
  return {cases.begin(), cases.end()};
}

}  // namespace cgrasp
