#include "cgrasp/planners/GraspPathSimplifier.h"

#include <ompl/geometric/PathSimplifier.h>

#include <algorithm>
#include <vector>

#include "cgrasp/goals/GraspGoal.h"

namespace cgrasp {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {
// Connects each waypoint to the farthest later waypoint it reaches by a valid motion.
void reduceGreedily(og::PathGeometric& path) {
  const ob::SpaceInformationPtr& si = path.getSpaceInformation();
  std::vector<ob::State*>& states = path.getStates();
  for (size_t i = 0; i + 2 < states.size(); ++i) {
    for (size_t j = states.size() - 1; j > i + 1; --j) {
      if (si->checkMotion(states[i], states[j])) {
        for (size_t k = i + 1; k < j; ++k) si->freeState(states[k]);
        states.erase(states.begin() + static_cast<long>(i) + 1,
                     states.begin() + static_cast<long>(j));
        break;
      }
    }
  }
}

// Pulls each interior waypoint part of the way towards the midpoint of its neighbours
// while both of its motions stay valid. In a normed space the path never gets longer
// (triangle inequality, convexity), and a detour through a far waypoint (a pre-grasp
// that the direct route needed, say) shrinks where the scene leaves room.
void pullWaypoints(og::PathGeometric& path, unsigned int rounds) {
  const ob::SpaceInformationPtr& si = path.getSpaceInformation();
  std::vector<ob::State*>& states = path.getStates();
  ob::State* mid = si->allocState();
  ob::State* candidate = si->allocState();
  for (unsigned int r = 0; r < rounds; ++r) {
    bool moved = false;
    for (size_t i = 1; i + 1 < states.size(); ++i) {
      const double before =
          si->distance(states[i - 1], states[i]) + si->distance(states[i], states[i + 1]);
      si->getStateSpace()->interpolate(states[i - 1], states[i + 1], 0.5, mid);
      for (double lambda : {0.5, 0.25}) {
        si->getStateSpace()->interpolate(states[i], mid, lambda, candidate);
        const double after =
            si->distance(states[i - 1], candidate) + si->distance(candidate, states[i + 1]);
        if (!(after < before * (1.0 - 1e-3))) continue;  // not worth the certification
        if (si->isValid(candidate) && si->checkMotion(states[i - 1], candidate) &&
            si->checkMotion(candidate, states[i + 1])) {
          si->copyState(states[i], candidate);
          moved = true;
          break;
        }
      }
    }
    if (!moved) break;
  }
  si->freeState(candidate);
  si->freeState(mid);
}

// Replaces the tail after some waypoint by the straight motion to a goal configuration
// when that is shorter than the rest of the path. A lazy GraspGoal offers its slots: each
// is evaluated only when it would shorten the path.
bool retarget(og::PathGeometric& path, const ob::GoalSampleableRegion& goal, unsigned int tries) {
  const ob::SpaceInformationPtr& si = path.getSpaceInformation();
  std::vector<ob::State*>& states = path.getStates();
  const auto* lazy = dynamic_cast<const GraspGoal*>(&goal);
  // Candidates: (state to measure from, slot or -1).
  std::vector<std::pair<ob::State*, long>> goals;
  if (lazy != nullptr && !lazy->evaluated()) {
    for (size_t k = 0; k < lazy->slotCount(); ++k) {
      goals.emplace_back(si->cloneState(lazy->slotState(k)), static_cast<long>(k));
    }
  } else {
    const unsigned int n = std::min(goal.maxSampleCount(), 1024U);
    for (unsigned int k = 0; k < n; ++k) {
      ob::State* g = si->allocState();
      goal.sampleGoal(g);
      goals.emplace_back(g, -1);
    }
  }
  // Suffix lengths: remaining[i] is the length from waypoint i to the end.
  std::vector<double> remaining(states.size(), 0.0);
  for (size_t i = states.size() - 1; i-- > 0;) {
    remaining[i] = remaining[i + 1] + si->distance(states[i], states[i + 1]);
  }
  bool changed = false;
  for (size_t i = 0; i + 1 < states.size() && !changed; ++i) {
    std::vector<std::pair<double, size_t>> order;
    for (size_t k = 0; k < goals.size(); ++k) {
      order.emplace_back(si->distance(states[i], goals[k].first), k);
    }
    std::sort(order.begin(), order.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    for (size_t k = 0, tried = 0; k < order.size() && tried < tries; ++k) {
      if (order[k].first >= remaining[i] * (1.0 - 1e-9)) break;  // no shorter
      auto& [g, slot] = goals[order[k].second];
      // A slot's first evaluation (admission, rating, replacement draws) can cost as much as
      // the motion: it counts as a try whether or not the member is then worth a motion.
      ++tried;
      if (slot >= 0) {
        // A slot's member may be a replacement draw near its spread configuration.
        if (lazy->member(static_cast<size_t>(slot)) == nullptr) continue;
        si->copyState(g, lazy->memberState(static_cast<size_t>(slot)));
        slot = -1;
        if (si->distance(states[i], g) >= remaining[i] * (1.0 - 1e-9)) continue;
      }
      if (si->isValid(g) && si->checkMotion(states[i], g)) {
        for (size_t j = i + 1; j < states.size(); ++j) si->freeState(states[j]);
        states.resize(i + 1);
        states.push_back(si->cloneState(g));
        changed = true;
        break;
      }
    }
  }
  for (auto& g : goals) si->freeState(g.first);
  return changed;
}
}  // namespace

SimplifyReport simplifyGraspPath(og::PathGeometric& path, const ob::GoalSampleableRegion* goal,
                                 const SimplifyOptions& options) {
  SimplifyReport report;
  report.length_before = path.length();
  if (path.getStateCount() < 2) {
    report.length_after = report.length_before;
    return report;
  }
  reduceGreedily(path);
  if (goal != nullptr) report.retargeted = retarget(path, *goal, options.retarget_goals);
  pullWaypoints(path, options.pull_rounds);
  if (path.getStateCount() > 2 && options.shortcut_attempts > 0) {
    // OMPL's shortcut makes waypoints of states inside valid motions, and the certified
    // validator forgives a press into the target between the states it checks: such a
    // waypoint may be strictly invalid (a deep wrap's pre-grasp, 0.35 mm into the target,
    // was one). Keep the shortcut only when every waypoint it leaves is valid.
    const og::PathGeometric before(path);
    og::PathSimplifier simplifier(path.getSpaceInformation());
    simplifier.shortcutPath(path, options.shortcut_attempts);
    reduceGreedily(path);
    const ob::SpaceInformationPtr& si = path.getSpaceInformation();
    const auto& states = path.getStates();
    if (!std::all_of(states.begin(), states.end(),
                     [&si](const ob::State* st) { return si->isValid(st); }))
      path = before;
  }
  report.length_after = path.length();
  return report;
}

}  // namespace cgrasp
