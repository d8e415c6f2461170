// Cases 1-4 for one object circle: a branch and bound over cells of (kappa1, s1) that
// finds each case's family or proves it empty, and the reason when none is found.
#include <algorithm>
#include <cmath>
#include <random>

#include "TangentCases.h"

namespace cgrasp::detail {

namespace {

// What the probes saw of one case, for the reason when it is infeasible.
struct CaseStats {
  int classified = 0, kappa_ok = 0, length_ok = 0, unresolved = 0;
  double k2_lo = kInf, k2_hi = -kInf, s2_lo = kInf, s2_hi = -kInf;
  void add(const TangentCaseSolution& e) {
    ++classified;
    k2_lo = std::min(k2_lo, e.kappa2);
    k2_hi = std::max(k2_hi, e.kappa2);
    if (e.status == TangentStatus::kKappa2OutOfRange) return;
    ++kappa_ok;
    s2_lo = std::min(s2_lo, e.s2);
    s2_hi = std::max(s2_hi, e.s2);
    if (e.status != TangentStatus::kLength2OutOfRange) ++length_ok;
  }
};

}  // namespace

void solveTangentCases(const std::shared_ptr<const Arm>& arm, const ObjectCircle& cir,
                       const GraspOptions& o, GraspSet* set) {
  const SectionSpec& sec1 = arm->section(0);
  const SectionSpec& sec2 = arm->section(1);
  const SectionSpec& sec3 = arm->section(2);
  const int g = std::max(1, o.family_grid);
  const double r = cir.radius;
  Range s3[2];
  // The reasons are written only when both directions fail: most arms wrap one way only,
  // and formatting the other's numbers would cost every analysis that succeeds.
  bool direction_fits[2];
  for (int direction = 0; direction < 2; ++direction) {
    const double sigma = wrapSign(direction);
    direction_fits[direction] = wrapFault(sec3, -sigma / r, r, o.wrap) == WrapFault::kNone;
    s3[direction] = wrapLengths(sec3, -sigma / r, r, o.wrap);
  }
  struct SearchBox {
    int direction, level;
    unsigned mask;       // cases the cell may hold
    unsigned delegated;  // cases its four children serve instead
    double k1c, s1c, hk, hs;
    TangentCaseSolution centre;
    float miss[4];  // how far the centre is from being a grasp of each case (when queued)
  };
  std::vector<SearchBox> boxes;
  boxes.reserve(static_cast<size_t>(32 * g * g + 64));
  CaseStats stats[4];
  std::vector<FeasiblePoint> points[4];
  std::vector<ParameterCell> cells[4];
  unsigned found = 0;
  int budget = std::max(0, o.refine_budget);
  bool any_inside = false;
  // Best-first queues, one per case, filled once the cover phase is over.
  std::vector<size_t> queue[4];
  bool queued = false;
  auto nearer = [&boxes](int c) {
    return [&boxes, c](size_t a, size_t b) { return boxes[a].miss[c] > boxes[b].miss[c]; };
  };
  const Eigen::Vector2d no_grad = Eigen::Vector2d::Zero();
  // A centre where section 1 ends inside the circle says nothing of the cell's other points
  // (which the bounds kept): it ranks as a middling miss, not a hopeless one.
  auto enqueue = [&](size_t index, int c) {
    SearchBox& b = boxes[index];
    if (b.centre.status >= TangentStatus::kNoCase) {
      const double k3 = -wrapSign(b.direction) / r;
      b.miss[c] =
          static_cast<float>(caseMiss(*arm, b.k1c, k3, b.centre, c + 1, no_grad, no_grad).total());
    }
    queue[c].push_back(index);
    std::push_heap(queue[c].begin(), queue[c].end(), nearer(c));
  };
  auto probe = [&](int direction, int level, double k1c, double s1c, double hk, double hs,
                   unsigned parent_mask) {
    --budget;
    const double sigma = wrapSign(direction);
    const CellProbe p = probeCell(*arm, cir, sigma, k1c, s1c, hk, hs, o.tolerance);
    const TangentCaseSolution& e = p.centre;
    if (e.status == TangentStatus::kEndsInside) any_inside = true;
    if (e.grasp_case > 0) {
      stats[e.grasp_case - 1].add(e);
      if (e.status == TangentStatus::kGrasp) {
        points[e.grasp_case - 1].push_back({direction, k1c, s1c});
        found |= 1u << (e.grasp_case - 1);
      }
    }
    const unsigned mask = p.mask & parent_mask;
    if (mask == 0u) return;
    boxes.push_back({direction, level, mask, 0u, k1c, s1c, hk, hs, e, {1.0f, 1.0f, 1.0f, 1.0f}});
    if (!queued) return;
    for (int c = 0; c < 4; ++c) {
      if (((mask & ~found) >> c) & 1u) enqueue(boxes.size() - 1, c);
    }
  };
  // About g x g cells to start, shaped so that both sides widen the bounds alike: what a
  // side adds to section 1's tip motion (rho_p) and, at the lever, its turn.
  const double s_max = sec1.length.max, lever = o.cell_shape_lever;
  const double widen_k = sec1.kappa.width() * (0.5 * s_max * s_max + lever * s_max);
  const double widen_s = sec1.length.width() * (1.0 + lever * sec1.kappa.maxAbs());
  const double aspect = widen_k > 0.0 && widen_s > 0.0 ? std::sqrt(widen_k / widen_s) : 1.0;
  const int gk = std::clamp(static_cast<int>(std::lround(g * aspect)), 1, 4 * g);
  const int gs = std::clamp(static_cast<int>(std::lround(g / aspect)), 1, 4 * g);
  const double hk0 = 0.5 * sec1.kappa.width() / gk, hs0 = 0.5 * sec1.length.width() / gs;
  for (int direction = 0; direction < 2; ++direction) {
    if (!direction_fits[direction]) continue;
    for (int i = 0; i < gk; ++i) {
      for (int j = 0; j < gs; ++j) {
        probe(direction, 0, sec1.kappa.min + hk0 * (2 * i + 1), sec1.length.min + hs0 * (2 * j + 1),
              hk0, hs0, 0xfu);
      }
    }
  }
  auto split = [&](size_t index, unsigned mask) {
    boxes[index].delegated = mask;
    const SearchBox b = boxes[index];
    const double hk = 0.5 * b.hk, hs = 0.5 * b.hs;
    for (int q = 0; q < 4; ++q) {
      probe(b.direction, b.level + 1, b.k1c + (q < 2 ? -hk : hk), b.s1c + (q % 2 == 0 ? -hs : hs),
            hk, hs, mask);
    }
  };
  // Down to cover_depth, every cell is split for every case it may hold (so the cells that
  // sampling draws from hug each family).
  const int cover = std::min(o.cover_depth, o.refine_depth);
  std::vector<size_t> leaves;
  for (size_t next = 0; next < boxes.size(); ++next) {
    if (boxes[next].level < cover && budget >= 4) {
      split(next, boxes[next].mask);
    } else {
      leaves.push_back(next);
    }
  }
  // Then best first, for each case without a point: its cell whose centre comes closest to
  // being a grasp of the case is split next, and from the second level on the centre also
  // starts a local search (polishTowardsCase). The cases take turns by evaluations spent,
  // so one the bounds cannot exclude does not starve the others.
  queued = true;
  for (int c = 0; c < 4; ++c) {
    for (size_t k : leaves) {
      if (((boxes[k].mask & ~found) >> c) & 1u) enqueue(k, c);
    }
  }
  constexpr int kPolishesPerCase = 8;
  int spent[4] = {0, 0, 0, 0}, polished[4] = {0, 0, 0, 0};
  while (budget >= 4) {
    int c = -1;
    for (int k = 0; k < 4; ++k) {
      if (((found >> k) & 1u) || queue[k].empty()) continue;
      if (c < 0 || spent[k] < spent[c]) c = k;
    }
    if (c < 0) break;
    std::pop_heap(queue[c].begin(), queue[c].end(), nearer(c));
    const size_t index = queue[c].back();
    queue[c].pop_back();
    const SearchBox b = boxes[index];
    if (b.delegated != 0u || b.level >= o.refine_depth) continue;
    const int before = budget;
    if (b.level > cover && polished[c] < kPolishesPerCase) {
      ++polished[c];
      double k1, s1;
      if (polishTowardsCase(*arm, cir, wrapSign(b.direction), c + 1, b.k1c, b.s1c,
                            1e-3 * b.hk + 1e-9, 1e-3 * b.hs + 1e-12, o.tolerance, &budget, &k1,
                            &s1)) {
        points[c].push_back({b.direction, k1, s1});
        found |= 1u << c;
      }
    }
    const unsigned mask = b.mask & ~found;
    if (mask != 0u) split(index, mask);
    spent[c] += before - budget;
  }
  // Each case's cells are the leaves of its own splits: disjoint, so rejection sampling
  // stays uniform in (kappa1, s1).
  for (const SearchBox& b : boxes) {
    const unsigned mask = b.mask & ~b.delegated;
    if (mask == 0u) continue;
    ParameterCell cell;
    cell.sheet = b.direction;
    cell.lo = {b.k1c - b.hk, b.s1c - b.hs, s3[b.direction].min};
    cell.hi = {b.k1c + b.hk, b.s1c + b.hs, s3[b.direction].max};
    cell.weight = std::max(2.0 * b.hk, 1e-300) * std::max(2.0 * b.hs, 1e-300) *
                  std::max(s3[b.direction].width(), 1e-300);
    for (int c = 0; c < 4; ++c) {
      if ((mask >> c) & 1u) cells[c].push_back(cell);
    }
  }
  for (int c = 0; c < 4; ++c) {
    CaseReport report;
    report.grasp_case = c + 1;
    CaseStats& st = stats[c];
    std::vector<FeasiblePoint>& pts = points[c];
    if (pts.empty() && !cells[c].empty()) {
      // Cells the bounds could not exclude, at the finest level: look inside them.
      st.unresolved = static_cast<int>(cells[c].size());
      std::mt19937_64 rng(0x9e3779b97f4a7c15ull + static_cast<unsigned>(c));
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      const int tries = std::min<int>(128, 4 * static_cast<int>(cells[c].size()));
      for (int t = 0; t < tries && pts.empty(); ++t) {
        const ParameterCell& cell = cells[c][static_cast<size_t>(t) % cells[c].size()];
        const double k1 = cell.lo[0] + unit(rng) * (cell.hi[0] - cell.lo[0]);
        const double s1 = cell.lo[1] + unit(rng) * (cell.hi[1] - cell.lo[1]);
        const TangentCaseSolution e =
            solveTangentCase(*arm, cir, k1, s1, wrapSign(cell.sheet), o.tolerance);
        if (e.status == TangentStatus::kGrasp && e.grasp_case == c + 1)
          pts.push_back({cell.sheet, k1, s1});
      }
    }
    if (!pts.empty()) {
      if (cells[c].empty()) {  // only where rounding kept no cell: the points are the family
        for (const auto& pt : pts) {
          ParameterCell cell;
          cell.sheet = pt.direction;
          cell.lo = {pt.k1, pt.s1, s3[pt.direction].min};
          cell.hi = {pt.k1, pt.s1, s3[pt.direction].max};
          cells[c].push_back(cell);
        }
      }
      report.feasible = true;
      report.families.push_back(
          makeTangentFamily(c + 1, arm, cir, o, s3, std::move(cells[c]), std::move(pts)));
    } else if (!direction_fits[0] && !direction_fits[1]) {
      report.reason =
          "clockwise wrap: " + wrapProblem(sec3, 3, -wrapSign(0) / r, r, o.wrap) +
          "; counter-clockwise wrap: " + wrapProblem(sec3, 3, -wrapSign(1) / r, r, o.wrap);
    } else if (st.unresolved > 0) {
      report.reason = "unresolved: no configuration found in " + std::to_string(st.unresolved) +
                      " cells of (kappa1, s1) that the bounds could not exclude (refine_depth " +
                      std::to_string(o.refine_depth) + ", refine_budget " +
                      std::to_string(o.refine_budget) + ")";
    } else if (st.classified == 0) {
      report.reason =
          std::string("out of reach: no (kappa1, s1) in section 1's range gives a section-2 ") +
          "circle with this case's tangencies" +
          (any_inside ? " (section 1 can end inside the object circle)" : "");
    } else if (st.kappa_ok == 0) {
      report.reason = "curvature out of range: this case needs kappa2 in " +
                      interval(st.k2_lo, st.k2_hi) + " 1/m over section 1's range, section 2 " +
                      "allows " + interval(sec2.kappa);
    } else if (st.length_ok == 0) {
      report.reason = "length out of range: where kappa2 fits, section 2 would need s2 in " +
                      interval(st.s2_lo, st.s2_hi) + " m, section 2 allows " +
                      interval(sec2.length);
    } else {
      report.reason = "coupled kappa-length limits exclude every solution";
    }
    set->cases.push_back(std::move(report));
  }
}

}  // namespace cgrasp::detail
