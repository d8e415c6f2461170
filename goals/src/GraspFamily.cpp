#include "cgrasp/goals/GraspFamily.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cgrasp {

Range admissibleLengths(const SectionSpec& spec, double kappa) {
  Range r{spec.length.min, spec.length.max};
  if (!spec.kappa.contains(kappa)) return {1.0, 0.0};
  // Each edge of the counter-clockwise polygon (kappa, s) is a half-plane, linear in s.
  const size_t n = spec.coupled_limits.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = spec.coupled_limits[i];
    const Eigen::Vector2d e = spec.coupled_limits[(i + 1) % n] - a;
    // e.x (s - a.s) - e.s (kappa - a.kappa) >= 0
    const double rhs = e.y() * (kappa - a.x());
    if (e.x() > 0.0) {
      r.min = std::max(r.min, a.y() + rhs / e.x());
    } else if (e.x() < 0.0) {
      r.max = std::min(r.max, a.y() + rhs / e.x());
    } else if (rhs > 0.0) {
      return {1.0, 0.0};
    }
  }
  return r;
}

namespace {

// std::uniform_real_distribution<double>(0, 1) on a 64-bit engine, value for value: the
// draw over 2^64, and the largest double below 1 where that rounds up to 1. libstdc++
// works out the engine's range with long-double logarithms on every call, which made the
// draws a fifth of a goal's set-up.
double unitDraw(std::mt19937_64& rng) {
  const double x = static_cast<double>(rng()) * 0x1.0p-64;
  return x < 1.0 ? x : std::nextafter(1.0, 0.0);
}
}  // namespace

void GraspFamily::setCells(std::vector<ParameterCell> cells) {
  cells_ = std::move(cells);
  cumulative_.clear();
  double total = 0.0;
  for (const auto& c : cells_) {
    total += c.weight;
    cumulative_.push_back(total);
  }
}

bool GraspFamily::sample(std::mt19937_64& rng, GraspConfiguration* out, int max_tries) const {
  if (cells_.empty()) return false;
  const int d = dimension();
  for (int attempt = 0; attempt < max_tries; ++attempt) {
    const double pick = unitDraw(rng) * cumulative_.back();
    const size_t index = static_cast<size_t>(
        std::upper_bound(cumulative_.begin(), cumulative_.end(), pick) - cumulative_.begin());
    const ParameterCell& cell = cells_[std::min(index, cells_.size() - 1)];
    double params[3];
    for (int j = 0; j < d; ++j) {
      const size_t k = static_cast<size_t>(j);
      params[j] = cell.lo[k] + unitDraw(rng) * (cell.hi[k] - cell.lo[k]);
    }
    if (evaluate(cell.sheet, params, out)) return true;
  }
  return false;
}

std::vector<GraspConfiguration> GraspFamily::enumerate(int k, std::uint64_t seed, int per_pick,
                                                       int extra) const {
  std::vector<GraspConfiguration> chosen;
  if (cells_.empty() || k <= 0) return chosen;
  // Candidates: the representative, then deterministic uniform samples. Distances are
  // measured on (kappa, length) of all sections, each scaled by its sampled spread.
  std::vector<GraspConfiguration> candidates{representative()};
  std::mt19937_64 rng(seed);
  const int wanted = std::max(0, per_pick) * k + std::max(0, extra);
  GraspConfiguration g;
  for (int i = 0; i < wanted; ++i) {
    if (sample(rng, &g, 16)) candidates.push_back(g);
  }
  const int n = candidates.front().q.sections();
  // Scaled (kappa, length) of every candidate, once: the selection loop is O(k m).
  Eigen::MatrixXd points(2 * n, static_cast<Eigen::Index>(candidates.size()));
  for (size_t i = 0; i < candidates.size(); ++i) {
    points.col(static_cast<Eigen::Index>(i)) << candidates[i].q.kappa, candidates[i].q.length;
  }
  const Eigen::VectorXd lo = points.rowwise().minCoeff();
  const Eigen::VectorXd span = points.rowwise().maxCoeff() - lo;
  const Eigen::VectorXd inv = span.unaryExpr([](double w) { return w > 1e-12 ? 1.0 / w : 0.0; });
  points = inv.asDiagonal() * (points.colwise() - lo);
  std::vector<double> nearest(candidates.size(), std::numeric_limits<double>::infinity());
  size_t next = 0;
  for (int picked = 0; picked < k; ++picked) {
    chosen.push_back(candidates[next]);
    const Eigen::VectorXd p = points.col(static_cast<Eigen::Index>(next));
    size_t best = 0;
    double best_d = -1.0;
    for (size_t i = 0; i < candidates.size(); ++i) {
      nearest[i] =
          std::min(nearest[i], (points.col(static_cast<Eigen::Index>(i)) - p).squaredNorm());
      if (nearest[i] > best_d) {
        best_d = nearest[i];
        best = i;
      }
    }
    if (!(best_d > 1e-18)) break;  // every candidate is already represented
    next = best;
  }
  return chosen;
}

}  // namespace cgrasp
