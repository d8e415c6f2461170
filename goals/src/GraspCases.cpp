// Grasping configurations for the ten cases of the paper's Table I (Secs. III-V), solved
// with one closed form (see GraspCases.h) and checked exactly against the arm.
#include "cgrasp/goals/GraspCases.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "cgrasp/kinematics/InputError.h"
#include "cgrasp/kinematics/PlanarKinematics.h"

namespace cgrasp {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// sin(x)/x from a known sin x, exact near 0 (the Taylor series of Sinc.h's sinc).
double sincFrom(double x, double sin_x) {
  if (std::abs(x) < 1e-3) {
    const double x2 = x * x;
    return 1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0));
  }
  return sin_x / x;
}

// v as printf's %.4g would write it (std::to_chars is specified so), without printf's cost.
std::string num(double v) {
  char buf[32];
  const std::to_chars_result r =
      std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 4);
  return std::string(buf, r.ptr);
}
std::string interval(double lo, double hi) {
  return "[" + num(lo) + ", " + num(hi) + "]";
}
std::string interval(const Range& r) {
  return interval(r.min, r.max);
}
const char* direction(double sigma) {
  return sigma > 0.0 ? "clockwise" : "counter-clockwise";
}

// Heading change of an arc of curvature kappa whose normal turns by the angle theta in
// (-pi, pi]: the representative of theta (mod 2 pi) on kappa's side of zero.
double headingChange(double theta, double kappa) {
  if (kappa > 0.0 && theta < 0.0) return theta + 2.0 * kPi;
  if (kappa < 0.0 && theta > 0.0) return theta - 2.0 * kPi;
  return theta;
}

// Curvature of the section that leaves `from` and ends tangent to (c, r), the next
// section continuing on that circle with curvature -sigma / r. False when `from` is on
// or inside the circle (no such section ends on it from outside).
bool tangentCurvature(const Eigen::Vector2d& from, const Eigen::Vector2d& n,
                      const Eigen::Vector2d& c, double r, double sigma, double* kappa,
                      Eigen::Vector2d* w) {
  *w = c - from;
  const double power = w->squaredNorm() - r * r;
  if (!(power > 1e-12 * r * r)) return false;
  *kappa = 2.0 * (w->dot(n) + sigma * r) / power;
  return true;
}

// The end of that section: its length and end pose, from the start's unit tangent t and
// normal n (so no trigonometry but one atan2). The end normal is normalize(n - kappa w),
// finite for every kappa including 0. The turn delta follows from
// (cos delta, sin delta) = (1 - kappa n.w, -kappa n x w) / |n - kappa w|; a small turn's
// length is the chord over sinc(delta / 2), with sin(delta / 2) from the half-angle
// formula (|delta| <= pi/2 there), which stays exact as kappa -> 0.
bool completeArc(const PlanarPose& from, const Eigen::Vector2d& t, const Eigen::Vector2d& n,
                 const Eigen::Vector2d& w, double kappa, const Eigen::Vector2d& c, double r,
                 double sigma, double* length, PlanarPose* end) {
  const Eigen::Vector2d m = n - kappa * w;
  const double norm = m.norm();
  if (!(norm > 1e-15)) return false;  // concentric: no tangency
  const double x = 1.0 - kappa * n.dot(w), y = -kappa * cross(n, w);
  const double theta = std::atan2(y, x);
  const double delta = headingChange(theta, kappa);
  end->point = c + (sigma * r / norm) * m;
  end->heading = from.heading + delta;
  if (std::abs(delta) > 0.5 * kPi) {
    *length = delta / kappa;  // a large turn implies kappa far from 0
  } else {
    const double half = 0.5 * delta;
    const double cos_half = std::sqrt(0.5 * (1.0 + x / norm));
    const double sin_half = y / (2.0 * norm * cos_half);
    const Eigen::Vector2d chord = end->point - from.point;
    // The chord runs along t(psi + delta/2) = cos(half) t + sin(half) n.
    *length = chord.dot(cos_half * t + sin_half * n) / sincFrom(half, sin_half);
  }
  return true;
}

// The wrap-compatible interval of a section of curvature kappa on a circle of radius r.
Range wrapLengths(const SectionSpec& spec, double kappa, double r, double wrap) {
  Range s = admissibleLengths(spec, kappa);
  s.min = std::max(s.min, wrap * kPi * r);
  s.max = std::min(s.max, 2.0 * kPi * r);
  return s;
}

// Why a section on a circle of radius r cannot provide the wrap, or "" when it can.
std::string wrapProblem(const SectionSpec& spec, int section, double kappa, double r, double wrap) {
  const std::string name = "section " + std::to_string(section);
  if (!spec.kappa.contains(kappa, 1e-12)) {
    return "curvature out of range: kappa" + std::to_string(section) + " = " + num(kappa) +
           " 1/m on the object circle, " + name + " allows " + interval(spec.kappa);
  }
  const Range s = admissibleLengths(spec, kappa);
  if (s.min > s.max) return "coupled limits of " + name + " admit no length at this curvature";
  if (s.max < wrap * kPi * r - 1e-12) {
    return "wrap too short: " + name + " reaches at most " + num(s.max) +
           " m < a*pi*r = " + num(wrap * kPi * r) + " m";
  }
  if (s.min > 2.0 * kPi * r + 1e-12) {
    return "wrap too long: " + name + " is at least " + num(s.min) +
           " m > 2*pi*r = " + num(2.0 * kPi * r) + " m";
  }
  return "";
}

void fillGeometry(GraspConfiguration* g, int tangent_count) {
  PlanarPose tips[4];
  planarTips(g->q, tips);
  for (int i = 0; i < 4; ++i) g->points[static_cast<size_t>(i)] = tips[i].point;
  g->tangent_points[0] = tips[1].point;
  g->tangent_points[1] = tips[2].point;
  g->tangent_count = tangent_count;
  g->wrap_direction = g->q.kappa[2] > 0.0 ? 1 : -1;
}

// ---------------------------------------------------------------------------------
// Cases 1-4.

enum class Status { kInside, kNoCase, kKappa2, kLength2, kLimits, kOk };

struct Eval14 {
  Status status = Status::kInside;
  int grasp_case = 0;
  double kappa2 = 0.0, s2 = 0.0;
};

Eval14 evaluate14(const Arm& arm, const ObjectCircle& cir, double k1, double s1, double sigma,
                  double tol) {
  Eval14 e;
  // Section 1's tip from one sincos: p1 = s1 (sinc(theta) T0 + cosc(theta) N0) with
  // T0 = (0, 1), N0 = (-1, 0), and its heading theta = kappa1 s1.
  const double theta = k1 * s1;
  const double sn = std::sin(theta), cs = std::cos(theta);
  const double sc = sincFrom(theta, sn);
  // (1 - cos x)/x = sin^2 x / (x (1 + cos x)) has no cancellation for small x.
  const double cc = std::abs(theta) < 1.0 ? sn * sc / (1.0 + cs) : (1.0 - cs) / theta;
  PlanarPose p1;
  p1.point = {-s1 * cc, s1 * sc};
  p1.heading = theta;
  const Eigen::Vector2d t1(-sn, cs), n1(-cs, -sn);
  Eigen::Vector2d w;
  if (!tangentCurvature(p1.point, n1, cir.center, cir.radius, sigma, &e.kappa2, &w)) return e;
  const double k2 = e.kappa2, k3 = -sigma / cir.radius;
  PlanarPose p2;
  if (!completeArc(p1, t1, n1, w, k2, cir.center, cir.radius, sigma, &e.s2, &p2)) return e;
  const bool external12 = k1 * k2 <= 0.0, external23 = k2 * k3 <= 0.0;
  e.status = Status::kNoCase;
  if (!external12 && std::abs(k1) > std::abs(k2)) return e;  // C2 contains C1: no case
  e.grasp_case = external12 ? (external23 ? 1 : 2) : (external23 ? 3 : 4);
  const SectionSpec& sec2 = arm.section(1);
  e.status = Status::kKappa2;
  if (!sec2.kappa.contains(k2, tol)) return e;
  e.status = Status::kLength2;
  if (!sec2.length.contains(e.s2, tol)) return e;
  e.status = Status::kLimits;
  if (!arm.section(0).admits(k1, s1, tol) || !sec2.admits(k2, e.s2, tol)) return e;
  e.status = Status::kOk;
  return e;
}

// The cheap part of evaluate14 for the set-up grid: kappa2 and the case only.
// `n1` is section 1's normal at p1, passed in so the grid can walk p1 without trigonometry.
Eval14 classify14(const Arm& arm, const Eigen::Vector2d& p1, const Eigen::Vector2d& n1, double k1,
                  const ObjectCircle& cir, double sigma, double tol) {
  Eval14 e;
  const Eigen::Vector2d w = cir.center - p1;
  const double power = w.squaredNorm() - cir.radius * cir.radius;
  if (!(power > 1e-12 * cir.radius * cir.radius)) return e;
  e.kappa2 = 2.0 * (w.dot(n1) + sigma * cir.radius) / power;
  const double k2 = e.kappa2, k3 = -sigma / cir.radius;
  const bool external12 = k1 * k2 <= 0.0, external23 = k2 * k3 <= 0.0;
  e.status = Status::kNoCase;
  if (!external12 && std::abs(k1) > std::abs(k2)) return e;
  e.grasp_case = external12 ? (external23 ? 1 : 2) : (external23 ? 3 : 4);
  e.status = arm.section(1).kappa.contains(k2, tol) ? Status::kLength2 : Status::kKappa2;
  return e;
}

class TangentFamily : public GraspFamily {
 public:
  struct Corner {
    int sheet;
    double k1, s1;
  };
  TangentFamily(int grasp_case, std::shared_ptr<const Arm> arm, const ObjectCircle& cir,
                const GraspOptions& options, const Range s3[2], std::vector<ParameterCell> cells,
                std::vector<Corner> corners)
      : GraspFamily(grasp_case),
        arm_(std::move(arm)),
        cir_(cir),
        options_(options),
        s3_{s3[0], s3[1]},
        corners_(std::move(corners)) {
    setCells(std::move(cells));
  }
  int dimension() const override { return 3; }
  std::vector<const char*> parameterNames() const override { return {"kappa1", "s1", "s3"}; }

  bool evaluate(int sheet, const double* p, GraspConfiguration* out) const override {
    const double sigma = sheet == 0 ? 1.0 : -1.0;
    const Eval14 e = evaluate14(*arm_, cir_, p[0], p[1], sigma, options_.tolerance);
    if (e.status != Status::kOk || e.grasp_case != graspCase()) return false;
    const Range& s3 = s3_[sheet];
    if (!s3.contains(p[2], options_.tolerance)) return false;
    out->grasp_case = graspCase();
    out->q = Configuration({p[0], e.kappa2, -sigma / cir_.radius}, {p[1], e.s2, p[2]});
    out->pair = -1;
    if (!arm_->admits(out->q, options_.tolerance)) return false;
    fillGeometry(out, 2);
    return true;
  }

  GraspConfiguration representative() const override {
    // The feasible grid corner nearest the corners' centroid, with s3 mid-interval.
    double ck = 0.0, cs = 0.0;
    for (const auto& c : corners_) {
      ck += c.k1;
      cs += c.s1;
    }
    ck /= static_cast<double>(corners_.size());
    cs /= static_cast<double>(corners_.size());
    const Range& k1r = arm_->section(0).kappa;
    const Range& s1r = arm_->section(0).length;
    const double wk = std::max(k1r.width(), 1e-12), ws = std::max(s1r.width(), 1e-12);
    const Corner* best = &corners_.front();
    double best_d = kInf;
    for (const auto& c : corners_) {
      const double d = std::pow((c.k1 - ck) / wk, 2) + std::pow((c.s1 - cs) / ws, 2);
      if (d < best_d) {
        best_d = d;
        best = &c;
      }
    }
    const Range& s3 = s3_[best->sheet];
    const double p[3] = {best->k1, best->s1, 0.5 * (s3.min + s3.max)};
    GraspConfiguration g;
    if (!evaluate(best->sheet, p, &g)) throw std::logic_error("grasp family: corner not feasible");
    return g;
  }

 private:
  std::shared_ptr<const Arm> arm_;
  ObjectCircle cir_;
  GraspOptions options_;
  Range s3_[2];
  std::vector<Corner> corners_;
};

struct CaseStats {
  int classified = 0, kappa_ok = 0, length_ok = 0, feasible = 0;
  double k2_lo = kInf, k2_hi = -kInf, s2_lo = kInf, s2_hi = -kInf;
};

void solveTangentCases(const std::shared_ptr<const Arm>& arm, const ObjectCircle& cir,
                       const GraspOptions& o, GraspSet* set) {
  const SectionSpec& sec1 = arm->section(0);
  const SectionSpec& sec2 = arm->section(1);
  const SectionSpec& sec3 = arm->section(2);
  const int g = std::max(1, o.family_grid);
  const double r = cir.radius;
  Range s3[2];
  std::string sheet_problem[2];
  for (int sheet = 0; sheet < 2; ++sheet) {
    const double sigma = sheet == 0 ? 1.0 : -1.0;
    sheet_problem[sheet] = wrapProblem(sec3, 3, -sigma / r, r, o.wrap);
    s3[sheet] = wrapLengths(sec3, -sigma / r, r, o.wrap);
  }
  // Grid of (kappa1, s1): (g+1)^2 corners on both sheets.
  const int side = g + 1;
  std::vector<Eval14> grid(static_cast<size_t>(2 * side * side));
  auto at = [side](int sheet, int i, int j) {
    return static_cast<size_t>((sheet * side + i) * side + j);
  };
  CaseStats stats[4];
  int inside = 0;
  const double dk = sec1.kappa.width() / g, ds = sec1.length.width() / g;
  std::vector<char> has_s2(grid.size(), 0);
  // The full evaluation (s2 and limits) only where kappa2 fits, or lazily for a cell.
  auto full = [&](int sheet, int i, int j) -> const Eval14& {
    const size_t k = at(sheet, i, j);
    if (!has_s2[k]) {
      const Eval14 e = evaluate14(*arm, cir, sec1.kappa.min + dk * i, sec1.length.min + ds * j,
                                  sheet == 0 ? 1.0 : -1.0, o.tolerance);
      if (e.grasp_case == grid[k].grasp_case) grid[k] = e;
      has_s2[k] = 1;
    }
    return grid[k];
  };
  for (int i = 0; i < side; ++i) {
    const double k1 = sec1.kappa.min + dk * i;
    // Walk section 1's tip along s1 by a fixed rigid step (the grid only selects cells;
    // every configuration is evaluated exactly).
    const PlanarPose start = advance(PlanarPose{}, k1, sec1.length.min);
    Eigen::Vector2d p = start.point;
    double cp = std::cos(start.heading), sp = std::sin(start.heading);
    const double half = 0.5 * k1 * ds, chord = ds * sinc(half);
    const double tx = -std::sin(half) * chord, tz = std::cos(half) * chord;
    const double cd = std::cos(k1 * ds), sd = std::sin(k1 * ds);
    for (int j = 0; j < side; ++j) {
      if (j > 0) {
        p += Eigen::Vector2d(cp * tx - sp * tz, sp * tx + cp * tz);
        const double c2 = cp * cd - sp * sd;
        sp = sp * cd + cp * sd;
        cp = c2;
      }
      const Eigen::Vector2d n1(-cp, -sp);
      for (int sheet = 0; sheet < 2; ++sheet) {
        if (!sheet_problem[sheet].empty()) continue;
        grid[at(sheet, i, j)] =
            classify14(*arm, p, n1, k1, cir, sheet == 0 ? 1.0 : -1.0, o.tolerance);
        const Eval14& e = grid[at(sheet, i, j)].status == Status::kLength2 ? full(sheet, i, j)
                                                                           : grid[at(sheet, i, j)];
        if (e.status == Status::kInside) ++inside;
        if (e.grasp_case == 0) continue;
        CaseStats& st = stats[e.grasp_case - 1];
        ++st.classified;
        st.k2_lo = std::min(st.k2_lo, e.kappa2);
        st.k2_hi = std::max(st.k2_hi, e.kappa2);
        if (e.status == Status::kKappa2) continue;
        ++st.kappa_ok;
        if (e.status == Status::kLength2) {
          st.s2_lo = std::min(st.s2_lo, e.s2);
          st.s2_hi = std::max(st.s2_hi, e.s2);
          continue;
        }
        ++st.length_ok;
        if (e.status == Status::kOk) ++st.feasible;
      }
    }
  }
  // Active cells of all four cases in one pass over the grid (the case of a point follows
  // from its curvature signs, so one evaluation serves every case). A cell is active for a
  // case when the hull of its corners' kappa2 (and s2, where known) meets section 2's
  // ranges: smooth closed forms make the hull a close estimate of the cell's values, so
  // thin feasible bands between grid points are kept. Where the corners disagree on the
  // case, a sliver of any case may pass between them: then every corner with values
  // bounds the hull.
  std::vector<ParameterCell> case_cells[4];
  for (auto& v : case_cells) v.reserve(static_cast<size_t>(2 * g * g));
  // A byte per grid point for a quick rejection of most cells: its case (bits 0-2),
  // whether it is unclassified (section 1 ends inside the circle, bit 3), and where its
  // kappa2 lies relative to section 2's range (bit 4 below, 5 inside, 6 above).
  std::vector<unsigned char> code(grid.size(), 0);
  for (size_t k = 0; k < grid.size(); ++k) {
    const Eval14& e = grid[k];
    unsigned c = static_cast<unsigned>(e.grasp_case);
    if (e.status == Status::kInside) {
      c |= 8u;
    } else {
      c |= e.kappa2 < sec2.kappa.min ? 16u : (e.kappa2 > sec2.kappa.max ? 64u : 32u);
    }
    code[k] = static_cast<unsigned char>(c);
  }
  for (int sheet = 0; sheet < 2; ++sheet) {
    if (!sheet_problem[sheet].empty()) continue;
    for (int i = 0; i < g; ++i) {
      for (int j = 0; j < g; ++j) {
        const size_t idx[4] = {at(sheet, i, j), at(sheet, i, j + 1), at(sheet, i + 1, j),
                               at(sheet, i + 1, j + 1)};
        {
          // Every kappa2 hull below is a sub-hull of the hull of all classified corners:
          // when those all lie on one side of section 2's range, so does every hull. Nor
          // is a cell of any case when its corners agree on "no case".
          const unsigned c0 = code[idx[0]], c1 = code[idx[1]], c2 = code[idx[2]], c3 = code[idx[3]];
          const unsigned sides = (c0 | c1 | c2 | c3) >> 4;
          if (sides == 0u || sides == 1u || sides == 4u) continue;
          const bool same_case = (((c0 ^ c1) | (c0 ^ c2) | (c0 ^ c3)) & 7u) == 0u;
          if (same_case && (c0 & 7u) == 0u) continue;
        }
        // kappa2 hulls of the corners of each case (index 0: classified, no case) and of
        // every classified corner, in one sweep over the four corners.
        double k_lo[5], k_hi[5];
        std::fill(k_lo, k_lo + 5, kInf);
        std::fill(k_hi, k_hi + 5, -kInf);
        double all_lo = kInf, all_hi = -kInf;
        const int first = grid[idx[0]].grasp_case;
        unsigned present = 0;
        bool mixed = false;
        for (size_t q : idx) {
          const Eval14& e = grid[q];
          mixed |= e.grasp_case != first;
          if (e.status == Status::kInside) continue;
          const size_t gc = static_cast<size_t>(e.grasp_case);
          present |= 1u << gc;
          k_lo[gc] = std::min(k_lo[gc], e.kappa2);
          k_hi[gc] = std::max(k_hi[gc], e.kappa2);
          all_lo = std::min(all_lo, e.kappa2);
          all_hi = std::max(all_hi, e.kappa2);
        }
        if ((present & 0x1eu) == 0 && !mixed) continue;
        if (all_lo > sec2.kappa.max || all_hi < sec2.kappa.min) continue;
        for (int c = 0; c < 4; ++c) {
          const bool mine = (present >> (c + 1)) & 1u;
          if (!mine && !mixed) continue;
          const double lo = mine ? k_lo[c + 1] : all_lo, hi = mine ? k_hi[c + 1] : all_hi;
          if (lo > sec2.kappa.max || hi < sec2.kappa.min) continue;
          auto counts = [&](size_t q) {
            return mine ? grid[q].grasp_case == c + 1 : grid[q].status != Status::kInside;
          };
          double s_lo = kInf, s_hi = -kInf;
          for (int d = 0; d < 4; ++d) {
            const size_t q = idx[d];
            if (!counts(q)) continue;
            const Eval14& f = full(sheet, i + d / 2, j + d % 2);
            if (f.status < Status::kKappa2) continue;
            s_lo = std::min(s_lo, f.s2);
            s_hi = std::max(s_hi, f.s2);
          }
          if (s_lo > sec2.length.max || s_hi < sec2.length.min) continue;
          ParameterCell cell;
          cell.sheet = sheet;
          cell.lo = {sec1.kappa.min + dk * i, sec1.length.min + ds * j, s3[sheet].min};
          cell.hi = {cell.lo[0] + dk, cell.lo[1] + ds, s3[sheet].max};
          cell.weight =
              std::max(dk, 1e-300) * std::max(ds, 1e-300) * std::max(s3[sheet].width(), 1e-300);
          case_cells[c].push_back(cell);
        }
      }
    }
  }
  // Adaptive refinement for the cases no grid point satisfies: a feasible set smaller than a
  // cell (typically a corner of section 2's ranges, kappa2 near its max with s2 near its min)
  // hides between corners whose hulls only just reach the ranges. Every cell that could hold
  // such points is split into quadrants, breadth first, down to `refine_depth` levels or until
  // `refine_budget` evaluations are spent; the cells left standing replace that case's grid
  // cells (they are disjoint, so rejection sampling stays uniform in (kappa1, s1)).
  unsigned needy = 0;
  for (int c = 0; c < 4; ++c) {
    if (stats[c].feasible == 0) needy |= 1u << c;
  }
  std::vector<TangentFamily::Corner> refined_corners[4];
  if (needy != 0u && o.refine_depth > 0) {
    // The cases a box may hold, from the hulls of kappa2 and s2 at its corners, each widened
    // by `grow` times its spread (a smooth map deviates from the corners' hull by a fraction
    // of their spread, so the margin stays conservative as boxes shrink). Corners that
    // disagree on the case bound every case by the hull of all classified corners.
    auto candidates = [&](const Eval14* const* pts, double grow) {
      double k_lo[5], k_hi[5], s_lo[5], s_hi[5];
      std::fill(k_lo, k_lo + 5, kInf);
      std::fill(k_hi, k_hi + 5, -kInf);
      std::fill(s_lo, s_lo + 5, kInf);
      std::fill(s_hi, s_hi + 5, -kInf);
      unsigned present = 0;
      bool mixed = false, off_circle = false;
      for (int d = 0; d < 4; ++d) {
        const Eval14& e = *pts[d];
        mixed |= e.grasp_case != pts[0]->grasp_case;
        if (e.status == Status::kInside) {
          off_circle = true;
          continue;
        }
        for (const size_t h : {static_cast<size_t>(e.grasp_case), size_t{0}}) {
          k_lo[h] = std::min(k_lo[h], e.kappa2);
          k_hi[h] = std::max(k_hi[h], e.kappa2);
          s_lo[h] = std::min(s_lo[h], e.s2);
          s_hi[h] = std::max(s_hi[h], e.s2);
          if (h == 0) break;
        }
        present |= 1u << e.grasp_case;
      }
      auto meets = [grow](double lo, double hi, const Range& range) {
        const double m = grow * (hi - lo);
        return lo - m <= range.max && hi + m >= range.min;
      };
      // Next to the circle (section 1 ending inside it on some corner) kappa2 and s2 grow
      // without bound, and the corners outside say nothing of the values in between.
      if (off_circle && present != 0u) return needy;
      unsigned mask = 0;
      for (int c = 0; c < 4; ++c) {
        if (!((needy >> c) & 1u)) continue;
        const size_t h = mixed ? 0 : static_cast<size_t>(c + 1);
        if (!mixed && !((present >> (c + 1)) & 1u)) continue;
        if (!(k_lo[h] <= k_hi[h])) continue;
        if (!meets(k_lo[h], k_hi[h], sec2.kappa) || !meets(s_lo[h], s_hi[h], sec2.length)) continue;
        mask |= 1u << c;
      }
      return mask;
    };
    struct Box {
      int sheet, level;
      unsigned mask;
      double k_lo, s_lo, dk, ds;
      Eval14 corner[4];  // (k_lo, s_lo), (k_lo, s_hi), (k_hi, s_lo), (k_hi, s_hi)
    };
    std::vector<Box> boxes;
    for (int sheet = 0; sheet < 2; ++sheet) {
      if (!sheet_problem[sheet].empty()) continue;
      for (int i = 0; i < g; ++i) {
        for (int j = 0; j < g; ++j) {
          Box b;
          b.sheet = sheet;
          b.level = 0;
          b.k_lo = sec1.kappa.min + dk * i;
          b.s_lo = sec1.length.min + ds * j;
          b.dk = dk;
          b.ds = ds;
          const Eval14* pts[4];
          for (int d = 0; d < 4; ++d) {
            b.corner[d] = full(sheet, i + d / 2, j + d % 2);
            pts[d] = &b.corner[d];
          }
          b.mask = candidates(pts, o.refine_margin);
          if (b.mask != 0u) boxes.push_back(b);
        }
      }
    }
    int budget = o.refine_budget;
    unsigned open = needy;  // needy cases still without a feasible point
    auto eval = [&](int sheet, double k1, double s1) {
      --budget;
      const Eval14 e = evaluate14(*arm, cir, k1, s1, sheet == 0 ? 1.0 : -1.0, o.tolerance);
      if (e.status == Status::kOk && ((needy >> (e.grasp_case - 1)) & 1u)) {
        refined_corners[e.grasp_case - 1].push_back({sheet, k1, s1});
        open &= ~(1u << (e.grasp_case - 1));
      }
      return e;
    };
    std::vector<ParameterCell> leaves[4];
    auto emit = [&](const Box& b) {
      ParameterCell cell;
      cell.sheet = b.sheet;
      cell.lo = {b.k_lo, b.s_lo, s3[b.sheet].min};
      cell.hi = {b.k_lo + b.dk, b.s_lo + b.ds, s3[b.sheet].max};
      cell.weight =
          std::max(b.dk, 1e-300) * std::max(b.ds, 1e-300) * std::max(s3[b.sheet].width(), 1e-300);
      for (int c = 0; c < 4; ++c) {
        if ((b.mask >> c) & 1u) leaves[c].push_back(cell);
      }
    };
    // Breadth first, so a spent budget leaves every region refined to a similar depth.
    for (size_t next = 0; next < boxes.size(); ++next) {
      const Box b = boxes[next];
      if (b.level >= o.refine_depth || budget < 5 || (b.mask & open) == 0u) {
        emit(b);
        continue;
      }
      // The 3x3 points of the box: its corners, edge midpoints and centre.
      const double hk = 0.5 * b.dk, hs = 0.5 * b.ds;
      Eval14 p[3][3];
      p[0][0] = b.corner[0];
      p[0][2] = b.corner[1];
      p[2][0] = b.corner[2];
      p[2][2] = b.corner[3];
      p[0][1] = eval(b.sheet, b.k_lo, b.s_lo + hs);
      p[1][0] = eval(b.sheet, b.k_lo + hk, b.s_lo);
      p[1][1] = eval(b.sheet, b.k_lo + hk, b.s_lo + hs);
      p[1][2] = eval(b.sheet, b.k_lo + hk, b.s_lo + b.ds);
      p[2][1] = eval(b.sheet, b.k_lo + b.dk, b.s_lo + hs);
      for (int qi = 0; qi < 2; ++qi) {
        for (int qj = 0; qj < 2; ++qj) {
          Box q;
          q.sheet = b.sheet;
          q.level = b.level + 1;
          q.k_lo = b.k_lo + hk * qi;
          q.s_lo = b.s_lo + hs * qj;
          q.dk = hk;
          q.ds = hs;
          const Eval14* pts[4];
          for (int d = 0; d < 4; ++d) {
            q.corner[d] = p[qi + d / 2][qj + d % 2];
            pts[d] = &q.corner[d];
          }
          q.mask = candidates(pts, o.refine_margin) & b.mask;
          if (q.mask != 0u) boxes.push_back(q);
        }
      }
    }
    for (int c = 0; c < 4; ++c) {
      if ((needy >> c) & 1u) case_cells[c] = std::move(leaves[c]);
    }
  }
  // Feasible grid points, once every lazy evaluation is in.
  std::vector<TangentFamily::Corner> case_corners[4];
  for (int sheet = 0; sheet < 2; ++sheet) {
    if (!sheet_problem[sheet].empty()) continue;
    for (int i = 0; i < side; ++i) {
      for (int j = 0; j < side; ++j) {
        const Eval14& e = grid[at(sheet, i, j)];
        if (e.status == Status::kOk) {
          case_corners[e.grasp_case - 1].push_back(
              {sheet, sec1.kappa.min + dk * i, sec1.length.min + ds * j});
        }
      }
    }
  }
  for (int c = 0; c < 4; ++c) {
    case_corners[c].insert(case_corners[c].end(), refined_corners[c].begin(),
                           refined_corners[c].end());
  }
  for (int c = 0; c < 4; ++c) {
    CaseReport report;
    report.grasp_case = c + 1;
    const CaseStats& st = stats[c];
    std::vector<ParameterCell>& cells = case_cells[c];
    std::vector<TangentFamily::Corner>& corners = case_corners[c];
    if (corners.empty() && !cells.empty()) {
      // No grid point is feasible but some cells may be: look inside them.
      std::mt19937_64 rng(0x9e3779b97f4a7c15ull + static_cast<unsigned>(c));
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      const int tries = std::min<int>(128, 4 * static_cast<int>(cells.size()));
      for (int t = 0; t < tries && corners.empty(); ++t) {
        const ParameterCell& cell = cells[static_cast<size_t>(t) % cells.size()];
        const double k1 = cell.lo[0] + unit(rng) * (cell.hi[0] - cell.lo[0]);
        const double s1 = cell.lo[1] + unit(rng) * (cell.hi[1] - cell.lo[1]);
        const Eval14 e = evaluate14(*arm, cir, k1, s1, cell.sheet == 0 ? 1.0 : -1.0, o.tolerance);
        if (e.status == Status::kOk && e.grasp_case == c + 1) {
          corners.push_back({cell.sheet, k1, s1});
        }
      }
    }
    if (!corners.empty()) {
      if (cells.empty()) {  // a degenerate (zero-width) box: the points are the family
        for (const auto& corner : corners) {
          ParameterCell cell;
          cell.sheet = corner.sheet;
          cell.lo = {corner.k1, corner.s1, s3[corner.sheet].min};
          cell.hi = {corner.k1, corner.s1, s3[corner.sheet].max};
          cells.push_back(cell);
        }
      }
      report.feasible = true;
      report.families.push_back(std::make_shared<TangentFamily>(
          c + 1, arm, cir, o, s3, std::move(cells), std::move(corners)));
    } else if (!sheet_problem[0].empty() && !sheet_problem[1].empty()) {
      report.reason =
          "clockwise wrap: " + sheet_problem[0] + "; counter-clockwise wrap: " + sheet_problem[1];
    } else if (st.classified == 0) {
      report.reason = "out of reach: no (kappa1, s1) on the " + std::to_string(side) + "x" +
                      std::to_string(side) +
                      " grid gives a section-2 circle with this case's tangencies" +
                      (inside > 0 ? " (section 1 can end inside the object circle)" : "");
    } else if (st.kappa_ok == 0) {
      report.reason = "curvature out of range: this case needs kappa2 in " +
                      interval(st.k2_lo, st.k2_hi) + " 1/m over section 1's range, section 2 " +
                      "allows " + interval(sec2.kappa);
    } else if (st.length_ok == 0) {
      report.reason = "length out of range: where kappa2 fits, section 2 would need s2 in " +
                      interval(st.s2_lo, st.s2_hi) + " m, section 2 allows " +
                      interval(sec2.length);
    } else {
      report.reason = "coupled kappa-length limits exclude every solution on the grid";
    }
    set->cases.push_back(std::move(report));
  }
}

// ---------------------------------------------------------------------------------
// Cases 5-10: section 1 ends tangent to the circle section 2 lies on.

struct BaseArc {
  double sigma = 1.0, k1 = 0.0, s1 = 0.0;
  PlanarPose p1;
  std::string problem;  // "" when section 1 is admissible
  int grasp_case = 0;
};

// Section 1 from the base to circle (c, r), section 2 on it with curvature -sigma / r.
// `cases` = {external, internal} case numbers.
BaseArc baseArc(const Arm& arm, const ObjectCircle& cir, double sigma, int external_case,
                int internal_case, double tol) {
  BaseArc b;
  b.sigma = sigma;
  Eigen::Vector2d w;
  const Eigen::Vector2d t0(0.0, 1.0), n0(-1.0, 0.0);  // at the base, heading 0
  if (!tangentCurvature(Eigen::Vector2d::Zero(), n0, cir.center, cir.radius, sigma, &b.k1, &w)) {
    b.problem = "out of reach: the arm's base lies inside the object circle";
    return b;
  }
  const double k2 = -sigma / cir.radius;
  // The base outside the circle makes an internal tangency one where C1 contains it.
  b.grasp_case = b.k1 * k2 <= 0.0 ? external_case : internal_case;
  const SectionSpec& sec1 = arm.section(0);
  if (!completeArc(PlanarPose{}, t0, n0, w, b.k1, cir.center, cir.radius, sigma, &b.s1, &b.p1)) {
    b.problem = "out of reach: section 1 cannot end tangent to the object circle";
  } else if (!sec1.kappa.contains(b.k1, tol)) {
    b.problem = "curvature out of range: kappa1 = " + num(b.k1) + " 1/m, section 1 allows " +
                interval(sec1.kappa);
  } else if (!sec1.length.contains(b.s1, tol)) {
    b.problem = (b.s1 > sec1.length.max ? "out of reach: s1 = " : "too close: s1 = ") + num(b.s1) +
                " m, section 1 allows " + interval(sec1.length);
  } else if (!sec1.admits(b.k1, b.s1, tol)) {
    b.problem = "coupled kappa-length limits of section 1 exclude kappa1 = " + num(b.k1) +
                ", s1 = " + num(b.s1);
  }
  return b;
}

// Cases 5-6: sections 2 and 3 on cir; free (s2, s3) with s2 + s3 in [a pi r, 2 pi r].
class OnCircleFamily : public GraspFamily {
 public:
  OnCircleFamily(int grasp_case, std::shared_ptr<const Arm> arm, const BaseArc& b, double r,
                 const GraspOptions& o, const Range& s2, const Range& s3)
      : GraspFamily(grasp_case), arm_(std::move(arm)), b_(b), r_(r), o_(o), s2_(s2), s3_(s3) {
    ParameterCell cell;
    cell.lo = {s2.min, s3.min, 0.0};
    cell.hi = {s2.max, s3.max, 0.0};
    cell.weight = std::max(s2.width(), 1e-300) * std::max(s3.width(), 1e-300);
    setCells({cell});
  }
  int dimension() const override { return 2; }
  std::vector<const char*> parameterNames() const override { return {"s2", "s3"}; }
  bool evaluate(int, const double* p, GraspConfiguration* out) const override {
    const double total = p[0] + p[1];
    if (total < o_.wrap * kPi * r_ - o_.tolerance || total > 2.0 * kPi * r_ + o_.tolerance)
      return false;
    const double k = -b_.sigma / r_;
    out->grasp_case = graspCase();
    out->q = Configuration({b_.k1, k, k}, {b_.s1, p[0], p[1]});
    out->pair = -1;
    if (!arm_->admits(out->q, o_.tolerance)) return false;
    fillGeometry(out, 1);
    return true;
  }
  GraspConfiguration representative() const override {
    // Middle of the feasible s2, then the middle of the s3 that completes the wrap.
    const double lo = o_.wrap * kPi * r_, hi = 2.0 * kPi * r_;
    const double s2 = 0.5 * (std::max(s2_.min, lo - s3_.max) + std::min(s2_.max, hi - s3_.min));
    const double s3 = 0.5 * (std::max(s3_.min, lo - s2) + std::min(s3_.max, hi - s2));
    const double p[2] = {s2, s3};
    GraspConfiguration g;
    if (!evaluate(0, p, &g)) throw std::logic_error("grasp family: representative infeasible");
    return g;
  }

 private:
  std::shared_ptr<const Arm> arm_;
  BaseArc b_;
  double r_;
  GraspOptions o_;
  Range s2_, s3_;
};

// Cases 7-10: section 2 on circle A to v1, section 3 on circle B; free s3.
class PairFamily : public GraspFamily {
 public:
  PairFamily(int grasp_case, std::shared_ptr<const Arm> arm, const BaseArc& b, double k2, double s2,
             double k3, const Range& s3, const GraspOptions& o, int pair)
      : GraspFamily(grasp_case),
        arm_(std::move(arm)),
        b_(b),
        k2_(k2),
        s2_(s2),
        k3_(k3),
        s3_(s3),
        o_(o),
        pair_(pair) {
    ParameterCell cell;
    cell.lo = {s3.min, 0.0, 0.0};
    cell.hi = {s3.max, 0.0, 0.0};
    cell.weight = std::max(s3.width(), 1e-300);
    setCells({cell});
  }
  int dimension() const override { return 1; }
  std::vector<const char*> parameterNames() const override { return {"s3"}; }
  bool evaluate(int, const double* p, GraspConfiguration* out) const override {
    if (!s3_.contains(p[0], o_.tolerance)) return false;
    out->grasp_case = graspCase();
    out->q = Configuration({b_.k1, k2_, k3_}, {b_.s1, s2_, p[0]});
    out->pair = pair_;
    if (!arm_->admits(out->q, o_.tolerance)) return false;
    fillGeometry(out, 2);
    return true;
  }
  GraspConfiguration representative() const override {
    const double p[1] = {0.5 * (s3_.min + s3_.max)};
    GraspConfiguration g;
    if (!evaluate(0, p, &g)) throw std::logic_error("grasp family: representative infeasible");
    return g;
  }

 private:
  std::shared_ptr<const Arm> arm_;
  BaseArc b_;
  double k2_, s2_, k3_;
  Range s3_;
  GraspOptions o_;
  int pair_;
};

void addReason(CaseReport* report, double sigma, const std::string& problem) {
  if (!report->reason.empty()) report->reason += "; ";
  report->reason += std::string(direction(sigma)) + " wrap: " + problem;
}

void solveOnCircleCases(const std::shared_ptr<const Arm>& arm, const ObjectCircle& cir,
                        const GraspOptions& o, GraspSet* set) {
  CaseReport reports[2];
  reports[0].grasp_case = 5;
  reports[1].grasp_case = 6;
  const double r = cir.radius;
  bool base_inside = false;
  for (double sigma : {1.0, -1.0}) {
    const BaseArc b = baseArc(*arm, cir, sigma, 5, 6, o.tolerance);
    if (b.grasp_case == 0) {
      base_inside = true;
      continue;
    }
    CaseReport& report = reports[b.grasp_case - 5];
    if (!b.problem.empty()) {
      addReason(&report, sigma, b.problem);
      continue;
    }
    const double k = -sigma / r;
    std::string problem;
    Range s2 = admissibleLengths(arm->section(1), k), s3 = admissibleLengths(arm->section(2), k);
    for (int i = 1; i < 3 && problem.empty(); ++i) {
      const SectionSpec& sec = arm->section(i);
      if (!sec.kappa.contains(k, o.tolerance)) {
        problem = "curvature out of range: kappa" + std::to_string(i + 1) + " = " + num(k) +
                  " 1/m on the object circle, section " + std::to_string(i + 1) + " allows " +
                  interval(sec.kappa);
      } else if ((i == 1 ? s2 : s3).min > (i == 1 ? s2 : s3).max) {
        problem = "coupled limits of section " + std::to_string(i + 1) + " admit no length";
      }
    }
    const double lo = o.wrap * kPi * r, hi = 2.0 * kPi * r;
    if (problem.empty() && s2.max + s3.max < lo - o.tolerance) {
      problem = "wrap too short: sections 2 and 3 reach at most " + num(s2.max + s3.max) +
                " m < a*pi*r = " + num(lo) + " m";
    } else if (problem.empty() && s2.min + s3.min > hi + o.tolerance) {
      problem = "wrap too long: sections 2 and 3 are at least " + num(s2.min + s3.min) +
                " m > 2*pi*r = " + num(hi) + " m";
    }
    if (!problem.empty()) {
      addReason(&report, sigma, problem);
      continue;
    }
    // Only the part of the box that can complete the wrap.
    const Range s2f{std::max(s2.min, lo - s3.max), std::min(s2.max, hi - s3.min)};
    const Range s3f{std::max(s3.min, lo - s2.max), std::min(s3.max, hi - s2.min)};
    report.families.push_back(
        std::make_shared<OnCircleFamily>(b.grasp_case, arm, b, r, o, s2f, s3f));
  }
  for (CaseReport& report : reports) {
    report.feasible = !report.families.empty();
    if (report.feasible) {
      report.reason.clear();
    } else if (report.reason.empty()) {
      report.reason = base_inside
                          ? "out of reach: the arm's base lies inside the object circle"
                          : (report.grasp_case == 5
                                 ? "no section-1 circle externally tangent to the object circle"
                                 : "no section-1 circle containing the object circle "
                                   "(it crosses the base's +z axis)");
    }
    set->cases.push_back(std::move(report));
  }
}

void requireCircle(const ObjectCircle& c, const char* what) {
  if (!c.center.allFinite() || !std::isfinite(c.radius) || !(c.radius > 0.0)) {
    throw InputError(std::string(what) + ": center (" + num(c.center.x()) + ", " +
                     num(c.center.y()) + ") radius " + num(c.radius) +
                     ": expected finite numbers and a positive radius");
  }
}

void requireOptions(const Arm& arm, const GraspOptions& o) {
  if (!(o.wrap > 0.0 && o.wrap <= 2.0)) {
    throw InputError("wrap: " + num(o.wrap) + " is outside (0, 2]");
  }
  if (arm.sectionCount() != 3) {
    throw InputError("arm '" + arm.name() + "': grasping configurations need 3 sections, got " +
                     std::to_string(arm.sectionCount()));
  }
  if (arm.isSpatial()) {
    throw InputError("arm '" + arm.name() + "': planar grasping needs a planar arm");
  }
}

}  // namespace

bool GraspSet::anyFeasible() const {
  return std::any_of(cases.begin(), cases.end(), [](const CaseReport& c) { return c.feasible; });
}

const CaseReport& GraspSet::report(int grasp_case) const {
  for (const auto& c : cases) {
    if (c.grasp_case == grasp_case) return c;
  }
  throw std::out_of_range("grasp case " + std::to_string(grasp_case) + " not in this set");
}

GraspSet solveGrasps(const Arm& arm, const ObjectCircle& cir, const GraspOptions& options) {
  requireOptions(arm, options);
  requireCircle(cir, "circle");
  auto shared = std::make_shared<const Arm>(arm);
  GraspSet set;
  set.circles = {cir};
  set.wrap = options.wrap;
  set.cases.reserve(6);
  solveTangentCases(shared, cir, options, &set);
  solveOnCircleCases(shared, cir, options, &set);
  return set;
}

Eigen::Vector2d internalTangentPoint(const ObjectCircle& cir1, const ObjectCircle& cir2) {
  requireCircle(cir1, "cir1");
  requireCircle(cir2, "cir2");
  const Eigen::Vector2d d = cir2.center - cir1.center;
  const double gap = d.norm() - (cir1.radius - cir2.radius);
  if (!(cir2.radius < cir1.radius) || !(std::abs(gap) <= 1e-9 * cir1.radius) || !(d.norm() > 0.0)) {
    throw InputError("circles: cir2 (center (" + num(cir2.center.x()) + ", " +
                     num(cir2.center.y()) + "), radius " + num(cir2.radius) +
                     ") is not internally tangent to cir1 (center (" + num(cir1.center.x()) + ", " +
                     num(cir1.center.y()) + "), radius " + num(cir1.radius) +
                     "): need |c1 - c2| = r1 - r2 > 0");
  }
  return cir1.center + cir1.radius * d / d.norm();
}

GraspSet solveGrasps(const Arm& arm, const ObjectCircle& cir1, const ObjectCircle& cir2,
                     const GraspOptions& o, int pair) {
  requireOptions(arm, o);
  const Eigen::Vector2d v1 = internalTangentPoint(cir1, cir2);
  auto shared = std::make_shared<const Arm>(arm);
  GraspSet set;
  set.circles = {cir1, cir2};
  set.wrap = o.wrap;
  CaseReport reports[4];
  for (int i = 0; i < 4; ++i) reports[i].grasp_case = 7 + i;
  bool base_inside = false;
  // Section 2 on A, section 3 on B: (A, B) = (cir1, cir2) for cases 7/9, swapped for 8/10.
  for (int swap = 0; swap < 2; ++swap) {
    const ObjectCircle& a = swap == 0 ? cir1 : cir2;
    const ObjectCircle& bcir = swap == 0 ? cir2 : cir1;
    for (double sigma : {1.0, -1.0}) {
      const BaseArc b = baseArc(arm, a, sigma, 7 + swap, 9 + swap, o.tolerance);
      if (b.grasp_case == 0) {
        base_inside = true;
        continue;
      }
      CaseReport& report = reports[b.grasp_case - 7];
      if (!b.problem.empty()) {
        addReason(&report, sigma, b.problem);
        continue;
      }
      // Section 2 along A from p1 to v1; internally tangent circles keep the turn's sign.
      const double k2 = -sigma / a.radius, k3 = -sigma / bcir.radius;
      const Eigen::Vector2d n1 = normalAt(b.p1.heading);
      const Eigen::Vector2d nv = k2 * (a.center - v1);
      const double theta = std::atan2(cross(n1, nv), n1.dot(nv));
      const double s2 = headingChange(theta, k2) / k2;
      const SectionSpec& sec2 = arm.section(1);
      std::string problem;
      if (!sec2.kappa.contains(k2, o.tolerance)) {
        problem = "curvature out of range: kappa2 = " + num(k2) + " 1/m on " +
                  (swap == 0 ? "cir1" : "cir2") + ", section 2 allows " + interval(sec2.kappa);
      } else if (!sec2.admits(k2, s2, o.tolerance)) {
        const Range s = admissibleLengths(sec2, k2);
        problem = "length out of range: section 2 needs s2 = " + num(s2) + " m to reach v1, " +
                  "it allows " + interval(s);
      } else {
        problem = wrapProblem(arm.section(2), 3, k3, bcir.radius, o.wrap);
      }
      if (!problem.empty()) {
        addReason(&report, sigma, problem);
        continue;
      }
      const Range s3 = wrapLengths(arm.section(2), k3, bcir.radius, o.wrap);
      report.families.push_back(
          std::make_shared<PairFamily>(b.grasp_case, shared, b, k2, s2, k3, s3, o, pair));
    }
  }
  for (CaseReport& report : reports) {
    report.feasible = !report.families.empty();
    if (report.feasible) {
      report.reason.clear();
    } else if (report.reason.empty()) {
      report.reason = base_inside ? "out of reach: the arm's base lies inside an object circle"
                                  : "no section-1 circle with this case's tangency";
    }
    set.cases.push_back(std::move(report));
  }
  return set;
}

GraspSet solveGrasps(const Arm& arm, const std::vector<Eigen::Vector2d>& polygon,
                     const GraspOptions& o, std::vector<TangentPair>* pairs_out) {
  const ObjectCircle mec = minimumEnclosingCircle(polygon);
  GraspSet set = solveGrasps(arm, mec, o);
  const std::vector<TangentPair> pairs = tangentPairs(polygon, mec);
  CaseReport reports[4];
  for (int i = 0; i < 4; ++i) {
    reports[i].grasp_case = 7 + i;
    if (pairs.empty()) {
      reports[i].reason =
          "no internally tangent pair: no vertex inside the enclosing circle bounds a side";
    }
  }
  for (size_t p = 0; p < pairs.size(); ++p) {
    set.circles.push_back(pairs[p].cir2);
    const GraspSet sub = solveGrasps(arm, pairs[p].cir1, pairs[p].cir2, o, static_cast<int>(p));
    for (int i = 0; i < 4; ++i) {
      const CaseReport& r = sub.cases[static_cast<size_t>(i)];
      for (const auto& f : r.families) reports[i].families.push_back(f);
      if (!r.feasible && reports[i].reason.empty()) {
        reports[i].reason = "pair " + std::to_string(p) + ": " + r.reason;
      }
    }
  }
  for (CaseReport& report : reports) {
    report.feasible = !report.families.empty();
    if (report.feasible) report.reason.clear();
    set.cases.push_back(std::move(report));
  }
  if (pairs_out) *pairs_out = pairs;
  return set;
}

}  // namespace cgrasp
