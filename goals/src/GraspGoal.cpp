#include "cgrasp/goals/GraspGoal.h"

#include <algorithm>
#include <limits>

#include "cgrasp/common/InputError.h"
#include "cgrasp/state_spaces/ContinuumStateSpace.h"

namespace cgrasp {

namespace ob = ompl::base;

/// A family the slots draw from.
struct GraspGoal::Family {
  GraspFamilyPtr family;
  int set_index = 0;
};

/// One slot: its spread configuration (draw 0), the replacement draws made so far, the
/// verdict and rating of each, and what the slot resolved to.
struct GraspGoal::Slot {
  struct Draw {
    GraspConfiguration grasp;
    bool sampled = false;      // false: the family's rejection sampler gave up
    signed char verdict = -1;  // -1 unknown, 0 rejected, 1 admitted
    bool rated = false;
    GraspRating rating;
  };
  std::size_t family = 0;
  std::vector<Draw> draws;
  /// The replacement stream, positioned after the last draw. Seeded at the first
  /// replacement draw: most slots never need one, and a generator is 2.5 KB of state that
  /// seeding writes in full.
  std::uint64_t seed = 0;
  std::unique_ptr<std::mt19937_64> rng;
  ob::State* spread_state = nullptr;
  ob::State* member_state = nullptr;
  int status = -1;  // -1 not evaluated, 0 no member, 1 member
  Entry entry;
};

GraspGoal::GraspGoal(const ob::SpaceInformationPtr& si, const std::vector<GraspSet>& sets,
                     const Options& options)
    : ob::GoalSampleableRegion(si), options_(options) {
  setThreshold(options.threshold);
  space_ = dynamic_cast<const ContinuumStateSpace*>(si->getStateSpace().get());
  if (!space_) throw InputError("GraspGoal: the state space is not a ContinuumStateSpace");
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
      families_.push_back(std::make_unique<Family>(Family{report.families[i], feasible[e].first}));
      const auto spread =
          report.families[i]->enumerate(static_cast<int>(share), seed, options.spread_per_slot, 4);
      for (size_t j = 0; j < spread.size(); ++j) {
        auto slot = std::make_unique<Slot>();
        slot->family = families_.size() - 1;
        Slot::Draw draw;
        draw.grasp = spread[j];
        draw.sampled = true;
        slot->draws.push_back(draw);
        slot->seed = (seed ^ 0x9e3779b97f4a7c15ULL) + 0x632be59bd9b4e019ULL * j;
        slot->spread_state = si->allocState();
        space_->setConfiguration(slot->spread_state, spread[j].q);
        slot->member_state = si->allocState();
        slots_.push_back(std::move(slot));
      }
    }
  }
  if (!options.lazy) {
    complete();
    if (entries_.empty()) {
      // The destructor does not run for a constructor that throws: free the slots here.
      for (auto& slot : slots_) {
        si->freeState(slot->spread_state);
        si->freeState(slot->member_state);
      }
      slots_.clear();
      throw InputError("GraspGoal: no grasping configuration is admitted");
    }
  }
}

GraspGoal::~GraspGoal() {
  for (auto& slot : slots_) {
    si_->freeState(slot->spread_state);
    si_->freeState(slot->member_state);
  }
}

bool GraspGoal::resolveLocked(std::size_t i) const {
  Slot& slot = *slots_[i];
  if (slot.status >= 0) return slot.status == 1;
  const GraspFamily& family = *families_[slot.family]->family;
  // The spread configuration, then (only with a filter) up to `oversample` draws.
  const size_t tries =
      options_.admit
          ? 1 + (stage_ == 0 ? options_.oversample
                             : std::max(options_.oversample, options_.fallback_oversample))
          : 1;
  for (size_t d = 0; d < tries; ++d) {
    if (d == slot.draws.size()) {
      Slot::Draw draw;
      if (!slot.rng) slot.rng = std::make_unique<std::mt19937_64>(slot.seed);
      draw.sampled = family.sample(*slot.rng, &draw.grasp);
      slot.draws.push_back(draw);
    }
    Slot::Draw& draw = slot.draws[d];
    if (!draw.sampled) continue;
    if (draw.verdict < 0) draw.verdict = !options_.admit || options_.admit(draw.grasp) ? 1 : 0;
    if (draw.verdict == 0) continue;
    if (options_.rate && !draw.rated) {
      draw.rating = options_.rate(draw.grasp);
      draw.rated = true;
    }
    if (draw.rating.force_closure) any_force_closure_ = 1;
    slot.entry = {draw.grasp, families_[slot.family]->set_index, draw.rating};
    space_->setConfiguration(slot.member_state, draw.grasp.q);
    slot.status = 1;
    return true;
  }
  slot.status = 0;
  return false;
}

bool GraspGoal::anyForceClosureLocked() const {
  if (any_force_closure_ < 0) {
    any_force_closure_ = 0;
    for (size_t i = 0; i < slots_.size() && options_.rate; ++i) {
      if (resolveLocked(i) && slots_[i]->entry.rating.force_closure) {
        any_force_closure_ = 1;
        break;
      }
    }
  }
  return any_force_closure_ == 1;
}

bool GraspGoal::inGoalLocked(std::size_t i) const {
  if (!resolveLocked(i)) return false;
  if (!options_.prefer_force_closure || !options_.rate) return true;
  return slots_[i]->entry.rating.force_closure || !anyForceClosureLocked();
}

bool GraspGoal::enterFallbackLocked() const {
  if (stage_ != 0 || !options_.admit || options_.fallback_oversample <= options_.oversample)
    return false;
  for (size_t i = 0; i < slots_.size(); ++i) {
    if (resolveLocked(i)) return false;  // some member: the goal is as defined
  }
  stage_ = 1;
  for (auto& slot : slots_) slot->status = -1;
  any_force_closure_ = -1;
  return true;
}

void GraspGoal::completeLocked() const {
  if (complete_.load(std::memory_order_relaxed)) return;
  enterFallbackLocked();
  std::vector<std::pair<const Entry*, std::size_t>> members;
  admitted_ = force_closure_ = 0;
  for (size_t i = 0; i < slots_.size(); ++i) {
    if (!resolveLocked(i)) continue;
    ++admitted_;
    if (slots_[i]->entry.rating.force_closure) ++force_closure_;
    members.emplace_back(&slots_[i]->entry, i);
  }
  any_force_closure_ = force_closure_ > 0 ? 1 : 0;
  // The preference comes after `admit`: a force-closure grasp that collides is no use,
  // and when none is free the goal falls back to every free grasp.
  if (options_.prefer_force_closure && force_closure_ > 0) {
    members.erase(std::remove_if(members.begin(), members.end(),
                                 [](const auto& e) { return !e.first->rating.force_closure; }),
                  members.end());
    std::stable_sort(members.begin(), members.end(), [](const auto& a, const auto& b) {
      return a.first->rating.quality > b.first->rating.quality;
    });
  }
  entries_.clear();
  states_.clear();
  member_slots_.clear();
  for (const auto& [entry, slot] : members) {
    entries_.push_back(*entry);
    states_.push_back(slots_[slot]->member_state);
    member_slots_.push_back(slot);
  }
  complete_.store(true, std::memory_order_release);
}

void GraspGoal::complete() const {
  if (complete_.load(std::memory_order_acquire)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  completeLocked();
}

void GraspGoal::sampleGoal(ob::State* st) const {
  complete();
  if (states_.empty()) return;  // maxSampleCount() is 0: planners do not ask
  const unsigned int i = next_.fetch_add(1, std::memory_order_relaxed);
  si_->copyState(st, states_[i % states_.size()]);
}

unsigned int GraspGoal::maxSampleCount() const {
  complete();
  return static_cast<unsigned int>(states_.size());
}

const std::vector<GraspGoal::Entry>& GraspGoal::entries() const {
  complete();
  return entries_;
}

std::size_t GraspGoal::admittedCount() const {
  complete();
  return admitted_;
}

std::size_t GraspGoal::forceClosureCount() const {
  complete();
  return force_closure_;
}

const ob::State* GraspGoal::goalState(std::size_t i) const {
  complete();
  return states_[i];
}

const ob::State* GraspGoal::slotState(std::size_t i) const {
  return slots_[i]->spread_state;
}

const GraspGoal::Entry* GraspGoal::member(std::size_t i) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return inGoalLocked(i) ? &slots_[i]->entry : nullptr;
}

GraspGoal::Membership GraspGoal::membership(std::size_t i) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!resolveLocked(i)) return Membership::None;
  if (!options_.prefer_force_closure || !options_.rate || slots_[i]->entry.rating.force_closure)
    return Membership::Member;
  if (any_force_closure_ < 0) return Membership::Undecided;
  return any_force_closure_ == 1 ? Membership::None : Membership::Member;
}

const ob::State* GraspGoal::memberState(std::size_t i) const {
  return slots_[i]->member_state;
}

bool GraspGoal::anyMember() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (complete_.load(std::memory_order_relaxed)) return !states_.empty();
  enterFallbackLocked();
  for (size_t i = 0; i < slots_.size(); ++i) {
    if (resolveLocked(i)) return true;  // a member exists, so the goal is not empty
  }
  return false;
}

std::size_t GraspGoal::evaluatedCount() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<std::size_t>(std::count_if(
      slots_.begin(), slots_.end(), [](const auto& slot) { return slot->status >= 0; }));
}

const GraspGoal::Entry* GraspGoal::findLocked(const ob::State* st) const {
  if (!complete_.load(std::memory_order_relaxed)) {
    // A member is a slot's spread configuration or one of its draws. Evaluated slots
    // answer from their member; an unevaluated one is evaluated when st is its spread
    // configuration. Only when nothing matched and some slot is still unknown (its member
    // could be a draw not made yet) is the whole set evaluated.
    bool unknown = false;
    for (size_t i = 0; i < slots_.size(); ++i) {
      const Slot& slot = *slots_[i];
      if (slot.status < 0 && si_->distance(st, slot.spread_state) <= threshold_) resolveLocked(i);
      if (slot.status < 0) {
        unknown = true;
        continue;
      }
      if (slot.status == 1 && si_->distance(st, slot.member_state) <= threshold_ && inGoalLocked(i))
        return &slot.entry;
    }
    if (!unknown && std::any_of(slots_.begin(), slots_.end(),
                                [](const auto& slot) { return slot->status == 1; }))
      return nullptr;
    completeLocked();  // everything, including the fallback draws of an empty first stage
  }
  for (size_t k = 0; k < states_.size(); ++k) {
    if (si_->distance(st, states_[k]) <= threshold_) return &slots_[member_slots_[k]]->entry;
  }
  return nullptr;
}

const GraspGoal::Entry* GraspGoal::find(const ob::State* st) const {
  if (complete_.load(std::memory_order_acquire)) {
    for (size_t k = 0; k < states_.size(); ++k) {
      if (si_->distance(st, states_[k]) <= threshold_) return &slots_[member_slots_[k]]->entry;
    }
    return nullptr;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  return findLocked(st);
}

std::size_t GraspGoal::nearestGoal(const ob::State* st, double* distance) const {
  complete();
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
  return find(st) != nullptr;
}

bool GraspGoal::isSatisfied(const ob::State* st, double* distance) const {
  if (distance == nullptr) return isSatisfied(st);
  const double d = distanceGoal(st);
  *distance = d;
  return d <= threshold_;
}

int GraspGoal::caseOf(const ob::State* st) const {
  const Entry* e = find(st);
  return e != nullptr ? e->grasp.grasp_case : 0;
}

void GraspGoal::readmit(std::function<bool(const GraspConfiguration&)> admit,
                        const std::function<bool(const GraspConfiguration&)>& unchanged) {
  std::lock_guard<std::mutex> lock(mutex_);
  options_.admit = std::move(admit);
  for (auto& slot : slots_) {
    for (auto& draw : slot->draws) {
      if (draw.verdict >= 0 && (!unchanged || !unchanged(draw.grasp))) draw.verdict = -1;
    }
    slot->status = -1;
  }
  any_force_closure_ = -1;
  stage_ = 0;
  entries_.clear();
  states_.clear();
  member_slots_.clear();
  admitted_ = force_closure_ = 0;
  next_.store(0, std::memory_order_relaxed);
  complete_.store(false, std::memory_order_release);
}

}  // namespace cgrasp
