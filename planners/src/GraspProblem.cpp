#include "cgrasp/planners/GraspProblem.h"

#include <set>
#include <sstream>

#include "cgrasp/common/InputError.h"
#include "cgrasp/common/Stopwatch.h"
#include "cgrasp/goals/ObjectCircle.h"
#include "cgrasp/validity/ExactPlanarChecker.h"
#include "cgrasp/validity/FclChecker.h"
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

GraspProblem::GraspProblem(Scene scene, const GraspProblemOptions& options)
    : scene_(std::move(scene)) {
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
  if (options.checker == CheckerKind::Fcl) {
    checker_ = std::make_shared<FclChecker>(scene_, FclCheckerOptions{options.capsule_excess});
  } else {
    checker_ = std::make_shared<ExactPlanarChecker>(scene_);
  }
  if (options.count_checks) {
    counter_ = std::make_shared<CountingChecker>(checker_);
    checker_ = counter_;
  }
  setup_ = std::make_shared<og::SimpleSetup>(space_);
  const ob::SpaceInformationPtr& si = setup_->getSpaceInformation();
  setup_->setStateValidityChecker(std::make_shared<ContinuumValidityChecker>(si, checker_));
  CertifiedMotionOptions motion;
  motion.target_forgiveness =
      checker_->targetForgiveness() > 0.0
          ? std::min(motion.target_forgiveness, checker_->targetForgiveness())
          : motion.target_forgiveness;
  si->setMotionValidator(std::make_shared<CertifiedMotionValidator>(si, checker_, motion));
  ob::ScopedState<> start(space_);
  space_->setConfiguration(start.get(), scene_.start);
  setup_->setStartState(start);
  start_valid_ = checker_->isValid(scene_.start);

  // The goal keeps only grasping configurations the scene leaves free: the analysis
  // ignores other objects and whether other sections cross the target (CONVENTIONS §4).
  for (const auto& set : sets_) {
    for (const auto& report : set.cases) {
      for (const auto& family : report.families) analytic_count_ += family->empty() ? 0 : 1;
    }
  }
  GraspGoal::Options goal_options = options.goal;
  const CollisionCheckerPtr checker = checker_;
  goal_options.admit = [checker](const GraspConfiguration& g) { return checker->isValid(g.q); };
  goal_options.oversample = options.candidates_per_family;
  // Rated against the target as the scene gives it (outline, friction, squeeze); only
  // the admitted configurations are rated, a few dozen, so set-up stays cheap.
  ForceClosureOptions rating = options.force_closure;
  rating.epsilon_only_if_needed = true;  // the goal needs the verdict and the quality only
  goal_options.rate = [arm, target, squeeze = scene_.squeeze,
                       fc = rating](const GraspConfiguration& g) {
    const GraspQuality quality = evaluateGrasp(arm, g.q, target, squeeze, fc);
    return GraspRating{quality.force_closure, quality.quality};
  };
  std::ostringstream why;
  if (!start_valid_) {
    Evaluation e;
    checker_->evaluate(scene_.start, &e);
    why << "the start configuration is not valid (hits:";
    for (const auto& h : e.hitNames(scene_)) why << " " << h;
    why << ")";
  }
  bool any_analytic = false;
  for (const auto& set : sets_) any_analytic = any_analytic || set.anyFeasible();
  if (!any_analytic) {
    if (!why.str().empty()) why << "; ";
    why << "no grasping configuration reaches target '" << scene_.target << "':";
    for (const auto& set : sets_) {
      for (const auto& report : set.cases)
        why << " case " << report.grasp_case << ": " << report.reason << ";";
    }
  } else {
    try {
      goal_ = std::make_shared<GraspGoal>(si, sets_, goal_options);
    } catch (const InputError&) {
      if (!why.str().empty()) why << "; ";
      why << "every grasping configuration of target '" << scene_.target
          << "' collides with the scene";
    }
  }
  reason_ = why.str();
  if (goal_) setup_->setGoal(goal_);
  timings_.problem_setup = stopwatch.seconds();
}

std::vector<int> GraspProblem::freeCases() const {
  std::set<int> cases;
  if (goal_) {
    for (const auto& entry : goal_->entries()) cases.insert(entry.grasp.grasp_case);
  }
  return {cases.begin(), cases.end()};
}

}  // namespace cgrasp
