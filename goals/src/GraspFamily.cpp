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

void GraspFamily::setCells(std::vector<ParameterCell> cells) {
  cells_ = std::move(cells);
  cumulative_.clear();
  double total = 0.0;
  for (const auto& c : cells_) {
    total += c.weight;
    cumulative_.push_back(total);
  }
}

bool GraspFamily::sampleParameters(std::mt19937_64& rng, int max_tries, int* sheet, double* params,
                                   GraspConfiguration* out) const {
  if (cells_.empty()) return false;
  const int d = dimension();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int attempt = 0; attempt < max_tries; ++attempt) {
    const double pick = unit(rng) * cumulative_.back();
    const size_t index = static_cast<size_t>(
        std::upper_bound(cumulative_.begin(), cumulative_.end(), pick) - cumulative_.begin());
    const ParameterCell& cell = cells_[std::min(index, cells_.size() - 1)];
    for (int j = 0; j < d; ++j) {
      const size_t k = static_cast<size_t>(j);
      params[j] = cell.lo[k] + unit(rng) * (cell.hi[k] - cell.lo[k]);
    }
    if (evaluate(cell.sheet, params, out)) {
      *sheet = cell.sheet;
      return true;
    }
  }
  return false;
}

bool GraspFamily::sample(std::mt19937_64& rng, GraspConfiguration* out, int max_tries) const {
  int sheet = 0;
  double params[3];
  return sampleParameters(rng, max_tries, &sheet, params, out);
}

std::vector<GraspConfiguration> GraspFamily::enumerate(int k, std::uint64_t seed, int per_pick,
                                                       int extra) const {
  std::vector<GraspConfiguration> chosen;
  if (cells_.empty() || k <= 0) return chosen;
  // Candidates: the representative, then deterministic uniform samples. Distances are
  // measured on (kappa, length) of all sections, each scaled by its sampled spread. A
  // sample is kept as its cell's sheet and parameters, and only the chosen are evaluated
  // again: a configuration is some 330 bytes, and a goal's set-up would otherwise write
  // tens of kilobytes of fresh memory that a short-lived process pays for page by page.
  struct Sample {
    int sheet;
    double params[3];
  };
  const GraspConfiguration first = representative();
  const int n = first.q.sections();
  const int wanted = std::max(0, per_pick) * k + std::max(0, extra);
  std::vector<Sample> samples;
  samples.reserve(static_cast<size_t>(wanted));
  Eigen::MatrixXd points(2 * n, wanted + 1);
  points.col(0) << first.q.kappa, first.q.length;
  std::mt19937_64 rng(seed);
  GraspConfiguration g;
  for (int i = 0; i < wanted; ++i) {
    Sample sample{};
    if (!sampleParameters(rng, 16, &sample.sheet, sample.params, &g)) continue;
    samples.push_back(sample);
    points.col(static_cast<Eigen::Index>(samples.size())) << g.q.kappa, g.q.length;
  }
  const size_t m = samples.size() + 1;
  auto candidates = points.leftCols(static_cast<Eigen::Index>(m));
  // Scaled (kappa, length) of every candidate, once: the selection loop is O(k m).
  const Eigen::VectorXd lo = candidates.rowwise().minCoeff();
  const Eigen::VectorXd span = candidates.rowwise().maxCoeff() - lo;
  const Eigen::VectorXd inv = span.unaryExpr([](double w) { return w > 1e-12 ? 1.0 / w : 0.0; });
  candidates = inv.asDiagonal() * (candidates.colwise() - lo);
  std::vector<double> nearest(m, std::numeric_limits<double>::infinity());
  chosen.reserve(std::min(m, static_cast<size_t>(k)));
  size_t next = 0;
  for (int picked = 0; picked < k; ++picked) {
    if (next == 0) {
      chosen.push_back(first);
    } else {
      // Evaluation is a function of the sheet and parameters: this is the sample again.
      const Sample& sample = samples[next - 1];
      evaluate(sample.sheet, sample.params, &g);
      chosen.push_back(g);
    }
    const Eigen::VectorXd p = candidates.col(static_cast<Eigen::Index>(next));
    size_t best = 0;
    double best_d = -1.0;
    for (size_t i = 0; i < m; ++i) {
      nearest[i] =
          std::min(nearest[i], (candidates.col(static_cast<Eigen::Index>(i)) - p).squaredNorm());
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
