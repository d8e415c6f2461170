#include "cgrasp/validity/CountingChecker.h"

namespace cgrasp {

CountingChecker::CountingChecker(CollisionCheckerPtr inner)
    : CollisionChecker(inner->scene()), inner_(std::move(inner)) {}

bool CountingChecker::collides(const Configuration& q) const {
  count_.fetch_add(1, std::memory_order_relaxed);
  return inner_->collides(q);
}

Margins CountingChecker::margins(const Configuration& q) const {
  count_.fetch_add(1, std::memory_order_relaxed);
  return inner_->margins(q);
}

Margins CountingChecker::cappedMargins(const Configuration& q, const Margins& cap) const {
  count_.fetch_add(1, std::memory_order_relaxed);
  return inner_->cappedMargins(q, cap);
}

void CountingChecker::evaluate(const Configuration& q, Evaluation* out) const {
  count_.fetch_add(1, std::memory_order_relaxed);
  inner_->evaluate(q, out);
}

}  // namespace cgrasp
