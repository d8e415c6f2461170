// Embedding cgrasp in your own OMPL set-up: take the continuum state space, the
// collision checker, the certified motion validator and the grasp goal, and plan with
// any stock OMPL planner. Run: embed_in_simple_setup [scene.yaml]
#include <cgrasp/goals/GraspCases.h>
#include <cgrasp/goals/GraspGoal.h>
#include <cgrasp/goals/ObjectCircle.h>
#include <cgrasp/state_spaces/ContinuumStateSpace.h>
#include <cgrasp/validity/CertifiedMotionValidator.h>
#include <cgrasp/validity/ExactPlanarChecker.h>
#include <cgrasp/validity/Scene.h>
#include <cgrasp/validity/StateValidity.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <iostream>

namespace ob = ompl::base;
namespace og = ompl::geometric;

int main(int argc, char** argv) {
  const std::string file = argc > 1 ? argv[1] : CGRASP_EXAMPLE_SCENE;
  const cgrasp::Scene scene = cgrasp::loadScene(file);

  // The state space over (kappa_i, s_i), scaled so its metric tracks backbone motion.
  auto space = std::make_shared<cgrasp::ContinuumStateSpace>(scene.arm);
  og::SimpleSetup ss(space);
  const ob::SpaceInformationPtr& si = ss.getSpaceInformation();

  // Validity on the exact tubes, and motions certified collision-free.
  auto checker = std::make_shared<cgrasp::ExactPlanarChecker>(scene);
  ss.setStateValidityChecker(std::make_shared<cgrasp::ContinuumValidityChecker>(si, checker));
  si->setMotionValidator(std::make_shared<cgrasp::CertifiedMotionValidator>(si, checker));

  // The goal: grasping configurations on the target's object circle, grown by the tip
  // section's tube radius, keeping those the scene leaves free.
  cgrasp::ObjectCircle circle = cgrasp::minimumEnclosingCircle(scene.targetObject().outline());
  circle.radius += scene.arm.section(scene.arm.sectionCount() - 1).radius - scene.squeeze;
  cgrasp::GraspOptions grasp_options;
  grasp_options.wrap = scene.wrap;
  const cgrasp::GraspSet grasps = cgrasp::solveGrasps(scene.arm, circle, grasp_options);
  cgrasp::GraspGoal::Options goal_options;
  goal_options.admit = [&](const cgrasp::GraspConfiguration& g) { return checker->isValid(g.q); };
  auto goal =
      std::make_shared<cgrasp::GraspGoal>(si, std::vector<cgrasp::GraspSet>{grasps}, goal_options);

  ob::ScopedState<> start(space);
  space->setConfiguration(start.get(), scene.start);
  ss.setStartState(start);
  ss.setGoal(goal);
  ss.setPlanner(std::make_shared<og::RRTConnect>(si));
  if (ss.solve(5.0) != ob::PlannerStatus::EXACT_SOLUTION) {
    std::cerr << "no path\n";
    return 1;
  }
  ss.simplifySolution();
  const og::PathGeometric& path = ss.getSolutionPath();
  const ob::State* last = path.getState(path.getStateCount() - 1);
  std::cout << "RRTConnect reached a case-" << goal->caseOf(last) << " grasp of '" << scene.target
            << "' in " << path.getStateCount() << " waypoints\n";
  return 0;
}
