#include "cgrasp/goals/GraspGoal.h"

#include <algorithm>
#include <limits>

#include "cgrasp/common/InputError.h"
#include "cgrasp/state_spaces/ContinuumStateSpace.h"

namespace cgrasp {

namespace ob = ompl::base;

GraspGoal::GraspGoal(const ob::SpaceInformationPtr& si, const std::vector<GraspSet>& sets,
                     const Options& options)
    : ob::GoalSampleableRegion(si) {
  setThreshold(options.threshold);
  const auto* space = dynamic_cast<const ContinuumStateSpace*>(si->getStateSpace().get());
  if (!space) throw InputError("GraspGoal: the state space is not a ContinuumStateSpace");
  // Spread the count evenly over (set, feasible case), then over that case's families.
  std::vector<std::pair<int, const CaseReport*>> feasible;
  for (size_t s = 0; s < sets.size(); ++s) {
    for (const auto& report : sets[s].cases) {
      if (report.feasible) feasible.emplace_back(static_cast<int>(s), &report);
    }
  }
  if (feasible.empty()) throw InputError("GraspGoal: no feasible grasping configuration");
  const size_t m = feasible.size();
  for (size_t e = 0; e < m; ++e) {
    const CaseReport& report = *feasible[e].second;
    const size_t quota = options.count / m + (e < options.count % m ? 1 : 0);
    const size_t f = report.families.size();
    for (size_t i = 0; i < f; ++i) {
      const size_t share = std::max<size_t>(1, quota / f + (i < quota % f ? 1 : 0));
      const std::uint64_t seed = options.seed * 1000003u + e * 101u + i;
      size_t kept = 0;
      for (const auto& g : report.families[i]->enumerate(static_cast<int>(share), seed)) {
        if (options.admit && !options.admit(g)) continue;
        entries_.push_back({g, feasible[e].first, {}});
        ++kept;
      }
      // Where the filter rejected some of the spread, uniform samples of the family top
      // the share up (at most `oversample` draws per missing configuration). Without a
      // filter nothing was rejected.
      if (!options.admit) continue;
      std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
      GraspConfiguration g;
      for (size_t draw = 0; kept < share && draw < (share - kept) * options.oversample; ++draw) {
        if (!report.families[i]->sample(rng, &g) || !options.admit(g)) continue;
        entries_.push_back({g, feasible[e].first, {}});
        ++kept;
      }
    }
  }
  if (entries_.empty()) throw InputError("GraspGoal: no grasping configuration is admitted");
  admitted_ = entries_.size();
  if (options.rate) {
    for (auto& entry : entries_) {
      entry.rating = options.rate(entry.grasp);
      if (entry.rating.force_closure) ++force_closure_;
    }
  }
  // The preference comes after `admit`: a force-closure grasp that collides is no use,
  // and when none is free the goal falls back to every free grasp.
  if (options.prefer_force_closure && force_closure_ > 0) {
    entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                  [](const Entry& e) { return !e.rating.force_closure; }),
                   entries_.end());
    std::stable_sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) {
      return a.rating.quality > b.rating.quality;
    });
  }
  for (const auto& entry : entries_) {
    ob::State* st = si->allocState();
    space->setConfiguration(st, entry.grasp.q);
    states_.push_back(st);
  }
}

GraspGoal::~GraspGoal() {
  for (ob::State* st : states_) si_->freeState(st);
}

void GraspGoal::sampleGoal(ob::State* st) const {
  const unsigned int i = next_.fetch_add(1, std::memory_order_relaxed);
  si_->copyState(st, states_[i % states_.size()]);
}

unsigned int GraspGoal::maxSampleCount() const {
  return static_cast<unsigned int>(states_.size());
}

std::size_t GraspGoal::nearestGoal(const ob::State* st, double* distance) const {
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < states_.size(); ++i) {
    const double d = si_->distance(st, states_[i]);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  if (distance) *distance = best_d;
  return best;
}

double GraspGoal::distanceGoal(const ob::State* st) const {
  double d = 0.0;
  nearestGoal(st, &d);
  return d;
}

bool GraspGoal::isSatisfied(const ob::State* st) const {
  return isSatisfied(st, nullptr);
}

bool GraspGoal::isSatisfied(const ob::State* st, double* distance) const {
  const double d = distanceGoal(st);
  if (distance) *distance = d;
  return d <= threshold_;
}

int GraspGoal::caseOf(const ob::State* st) const {
  double d = 0.0;
  const std::size_t i = nearestGoal(st, &d);
  return d <= threshold_ ? entries_[i].grasp.grasp_case : 0;
}

}  // namespace cgrasp
