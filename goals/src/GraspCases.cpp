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
  bool has_arc = false;  ///< s2 computed (always where kappa2 fits, or when asked for)
};

// Where section 1 of (kappa1, s1) ends and what section 2 does from there, kept for the
// cell bounds: section 1's tip, its normal, w = c - p1, and section 2's turn delta
// (the angle from n1 to section 2's end normal) and chord.
struct Geometry14 {
  Eigen::Vector2d p1 = Eigen::Vector2d::Zero(), n1 = Eigen::Vector2d::Zero();
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  double turn = 0.0, chord = 0.0;
};

Eval14 evaluate14(const Arm& arm, const ObjectCircle& cir, double k1, double s1, double sigma,
                  double tol, Geometry14* geo = nullptr, bool full = false) {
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
  if (geo != nullptr) {
    geo->p1 = p1.point;
    geo->n1 = n1;
  }
  if (!tangentCurvature(p1.point, n1, cir.center, cir.radius, sigma, &e.kappa2, &w)) return e;
  const double k2 = e.kappa2, k3 = -sigma / cir.radius;
  const bool external12 = k1 * k2 <= 0.0, external23 = k2 * k3 <= 0.0;
  const bool no_case = !external12 && std::abs(k1) > std::abs(k2);  // C2 contains C1
  const SectionSpec& sec2 = arm.section(1);
  const bool kappa_ok = sec2.kappa.contains(k2, tol);
  // Section 2's end (one atan2 and a square root) only where it can matter.
  if (full || (!no_case && kappa_ok)) {
    PlanarPose p2;
    if (!completeArc(p1, t1, n1, w, k2, cir.center, cir.radius, sigma, &e.s2, &p2)) return e;
    e.has_arc = true;
    if (geo != nullptr) {
      geo->m = n1 - k2 * w;
      geo->turn = p2.heading - p1.heading;
      geo->chord = (p2.point - p1.point).norm();
    }
  }
  e.status = Status::kNoCase;
  if (no_case) return e;
  e.grasp_case = external12 ? (external23 ? 1 : 2) : (external23 ? 3 : 4);
  e.status = Status::kKappa2;
  if (!kappa_ok) return e;
  e.status = Status::kLength2;
  if (!sec2.length.contains(e.s2, tol)) return e;
  e.status = Status::kLimits;
  if (!arm.section(0).admits(k1, s1, tol) || !sec2.admits(k2, e.s2, tol)) return e;
  e.status = Status::kOk;
  return e;
}

// The cases (bit c - 1 for case c) that the sign pattern allows somewhere in a cell whose
// kappa1 lies in [k1_lo, k1_hi] and kappa2 in [k2_lo, k2_hi]; kappa3 = k3 is fixed.
// C1-C2 is external iff kappa1 kappa2 <= 0, internal needs 0 < kappa1/kappa2 and
// |kappa1| <= |kappa2|; C2-C3 is external iff kappa2 kappa3 <= 0 (a straight section 2
// is external to both).
unsigned caseMask(double k1_lo, double k1_hi, double k2_lo, double k2_hi, double k3) {
  unsigned mask = 0;
  auto add = [&mask](bool external12, bool external23) {
    mask |= 1u << (external12 ? (external23 ? 0 : 1) : (external23 ? 2 : 3));
  };
  if (k2_lo <= 0.0 && k2_hi >= 0.0) add(true, true);
  if (k2_hi > 0.0) {
    const bool external23 = k3 < 0.0;
    if (k1_lo <= 0.0) add(true, external23);
    if (k1_hi > 0.0 && std::max(k1_lo, 0.0) <= k2_hi) add(false, external23);
  }
  if (k2_lo < 0.0) {
    const bool external23 = k3 > 0.0;
    if (k1_hi >= 0.0) add(true, external23);
    if (k1_lo < 0.0 && std::min(k1_hi, 0.0) >= k2_lo) add(false, external23);
  }
  return mask;
}

// One cell of (kappa1, s1): the exact evaluation at its centre and the cases the whole
// cell may hold, from sound bounds of kappa2 and s2 over it.
struct CellProbe {
  Eval14 centre;
  unsigned mask = 0;
};

// The bounds follow from how far section 1's tip and normal can move over the cell of
// half-widths (hk, hs): |dp1/ds1| = 1 and |dp1/dkappa1| <= s1^2 / 2, so p1 stays within
// rho_p of the centre's; its heading kappa1 s1 moves by at most dtheta, and n1 by at most
// that angle. Then, with w = c - p1 (|w| within d +- rho_p, d at the centre) and u = w / |w|
// (within 2 rho_p / d of the centre's), kappa2 = 2 (w.n1 + sigma r) / (|w|^2 - r^2) is
// bounded term by term in the split described below, then by the mean-value form;
// section 2's end normal is m / |m| with m = n1 - kappa2 w, whose direction moves by at
// most asin(x) <= x / sqrt(1 - x^2), x = rho_m / |m|; its turn delta (n1 to m) by that plus
// dtheta, its chord |T - p1| (T = c + sigma r m / |m|) by rho_p + r times it, and
// s2 = chord / sinc(delta / 2) is monotone in |delta| on [0, 2 pi).
CellProbe probeCell(const Arm& arm, const ObjectCircle& cir, double sigma, double k1c, double s1c,
                    double hk, double hs, double tol) {
  CellProbe probe;
  Geometry14 geo;
  probe.centre = evaluate14(arm, cir, k1c, s1c, sigma, tol, &geo);
  const SectionSpec& sec2 = arm.section(1);
  const double r = cir.radius, k3 = -sigma / r;
  const double s_far = std::abs(s1c) + hs;
  const double dtheta = hk * s_far + hs * std::abs(k1c);
  const double rho_n = std::min(2.0, dtheta);
  const double rho_p = hs + 0.5 * hk * s_far * s_far;
  const double d = (cir.center - geo.p1).norm();
  if (d + rho_p <= r) {  // section 1 ends inside the circle everywhere in the cell
    return probe;
  }
  // kappa2 over the cell (unbounded where section 1 may end on the circle), cut to section 2's
  // range: only points inside it can be feasible, so the bounds below need hold only there.
  double k2_lo = sec2.kappa.min - tol, k2_hi = sec2.kappa.max + tol;
  const bool outside = d - rho_p > r;
  // kappa2 = A + B with u = w / |w|:  A = 2 (u.n1) / (|w| + r) is tame, and
  // B = 2 r sigma (1 + sigma u.n1) / (|w|^2 - r^2) carries the blow-up at the circle with a
  // known sign, so a cell that reaches the circle still bounds kappa2 on one side.
  const double den_hi = (d + rho_p) * (d + rho_p) - r * r;
  const double den_lo = outside ? (d - rho_p) * (d - rho_p) - r * r : 0.0;
  const Eigen::Vector2d u = (cir.center - geo.p1) / d;
  const double un_e = 2.0 * rho_p / d + rho_n;
  const double un_lo = std::max(-1.0, u.dot(geo.n1) - un_e);
  const double un_hi = std::min(1.0, u.dot(geo.n1) + un_e);
  const double y_lo = d - rho_p + r, y_hi = d + rho_p + r;  // |w| + r > 0: d + rho_p > r
  const double a_lo = un_lo >= 0.0 ? 2.0 * un_lo / y_hi : 2.0 * un_lo / std::max(y_lo, 1e-300);
  const double a_hi = un_hi >= 0.0 ? 2.0 * un_hi / std::max(y_lo, 1e-300) : 2.0 * un_hi / y_hi;
  const double z_lo = sigma > 0.0 ? 1.0 + un_lo : 1.0 - un_hi;  // 1 + sigma u.n1 in [0, 2]
  const double z_hi = sigma > 0.0 ? 1.0 + un_hi : 1.0 - un_lo;
  const double b_small = 2.0 * r * std::max(0.0, z_lo) / den_hi;
  const double b_large = den_lo > 0.0 ? 2.0 * r * z_hi / den_lo : kInf;
  double lo = a_lo + (sigma > 0.0 ? b_small : -b_large);
  double hi = a_hi + (sigma > 0.0 ? b_large : -b_small);
  if (outside) {
    // The mean-value form is tighter once cells are small: with t1 section 1's tangent and
    // q = dp1/dkappa1 (|q| <= s1^2 / 2),
    //   dkappa2/ds1 = 2 (w.t1)(kappa2 - kappa1) / D,
    //   dkappa2/dkappa1 = 2 (kappa2 w.q - q.n1 - s1 w.t1) / D,
    // bounded over the cell by the enclosures above (moving p1 along t1 leaves w.n1 alone,
    // which the bounds of the numerator cannot see).
    const Eigen::Vector2d t1(-geo.n1.y(), geo.n1.x());
    const double wt = std::abs((cir.center - geo.p1).dot(t1)) + rho_p + d * rho_n;
    const double k2_abs = std::max(std::abs(lo), std::abs(hi));
    const double k12 = std::max(std::abs(hi - (k1c - hk)), std::abs(lo - (k1c + hk)));
    const double q = 0.5 * s_far * s_far;
    const double grad_s = 2.0 * wt * k12 / den_lo;
    const double grad_k = 2.0 * (k2_abs * (d + rho_p) * q + q + s_far * wt) / den_lo;
    const double spread = grad_s * hs + grad_k * hk;
    lo = std::max(lo, probe.centre.kappa2 - spread);
    hi = std::min(hi, probe.centre.kappa2 + spread);
  }
  k2_lo = std::max(k2_lo, lo);
  k2_hi = std::min(k2_hi, hi);
  if (k2_lo > k2_hi) {
    return probe;
  }
  probe.mask = caseMask(k1c - hk, k1c + hk, k2_lo, k2_hi, k3);
  if (probe.mask == 0u) {
    return probe;
  }
  if (!outside || probe.centre.status < Status::kNoCase) return probe;
  if (!probe.centre.has_arc) {  // the cell's s2 bound needs the centre's section 2
    const PlanarPose p1{geo.p1, k1c * s1c};
    const Eigen::Vector2d t1(geo.n1.y(), -geo.n1.x()), w = cir.center - geo.p1;
    const double k2 = probe.centre.kappa2;
    PlanarPose p2;
    if (!completeArc(p1, t1, geo.n1, w, k2, cir.center, r, sigma, &probe.centre.s2, &p2)) {
      return probe;
    }
    probe.centre.has_arc = true;
    geo.m = geo.n1 - k2 * w;
    geo.turn = p2.heading - p1.heading;
    geo.chord = (p2.point - p1.point).norm();
  }
  const double k2c = probe.centre.kappa2;
  const double m_norm = geo.m.norm();
  const double dk2 = std::max(std::abs(k2_hi - k2c), std::abs(k2_lo - k2c));
  const double rho_m = rho_n + dk2 * (d + rho_p) + std::abs(k2c) * rho_p;
  if (!(rho_m < 0.9 * m_norm)) return probe;
  const double x = rho_m / m_norm;
  const double alpha = x / std::sqrt(1.0 - x * x);  // >= asin(x), the angle m can turn by
  const double chord_e = rho_p + r * alpha;
  const double chord_lo = std::max(0.0, geo.chord - chord_e), chord_hi = geo.chord + chord_e;
  const double turn_e = dtheta + alpha;
  const Range& s2r = sec2.length;
  // s2 = chord / sinc(|delta| / 2), increasing in |delta| on [0, 2 pi).
  auto meets = [&](double abs_lo, double abs_hi, double s2_lo, double s2_hi) {
    if (s2_lo > s2r.max + tol || s2_hi < s2r.min - tol) return false;
    s2_lo = std::max(s2_lo, chord_lo / sinc(0.5 * abs_lo));
    if (abs_hi < 2.0 * kPi) s2_hi = std::min(s2_hi, chord_hi / sinc(0.5 * abs_hi));
    return s2_lo <= s2r.max + tol && s2_hi >= s2r.min - tol;
  };
  bool possible = true;
  if (k2_lo > 0.0 || k2_hi < 0.0) {
    // kappa2 keeps one sign: |delta| lies in (0, 2 pi) and s2 = |delta| / |kappa2| too. The
    // centre's |delta| moves by at most turn_e; where that leaves (0, 2 pi) the branch wraps
    // to the far end, which becomes a second piece.
    double turn = geo.turn;  // on the centre's side of zero: move it to the cell's side
    if (k2_lo > 0.0 && turn < 0.0) turn += 2.0 * kPi;
    if (k2_hi < 0.0 && turn > 0.0) turn -= 2.0 * kPi;
    const double a = std::abs(turn), two_pi = 2.0 * kPi;
    const double k_min = std::min(std::abs(k2_lo), std::abs(k2_hi));
    const double k_max = std::max(std::abs(k2_lo), std::abs(k2_hi));
    auto piece = [&](double from, double to) { return meets(from, to, from / k_max, to / k_min); };
    const double turn_lo = a - turn_e, turn_hi = a + turn_e;
    possible = piece(std::max(turn_lo, 0.0), std::min(turn_hi, two_pi));
    if (!possible && turn_lo < 0.0) possible = piece(two_pi + turn_lo, two_pi);
    if (!possible && turn_hi > two_pi) possible = piece(0.0, turn_hi - two_pi);
  } else {
    possible = meets(0.0, 2.0 * kPi, 0.0, kInf);  // only s2 >= chord
  }
  if (!possible) {
    probe.mask = 0;
  }
  return probe;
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
    // The feasible point found at set-up nearest the centroid of all found, s3 mid-interval.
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

// What keeps an evaluated point from being a grasp of `grasp_case`, as residuals in units
// of the ranges' widths (zero when met), each with its gradient in (kappa1, s1) given the
// gradients of kappa2 and s2 there: section 2's kappa2 and s2 ranges (aimed slightly
// inside), and the curvature signs of the case (kappa1 and kappa2 pushed to the sign they
// need, |kappa1| <= |kappa2| for an internal C1-C2).
struct CaseMiss {
  int count = 0;
  double value[4] = {0.0, 0.0, 0.0, 0.0};
  Eigen::Vector2d grad[4];
  double total() const {
    double t = 0.0;
    for (int i = 0; i < count; ++i) t += std::abs(value[i]);
    return t;
  }
};

CaseMiss caseMiss(const Arm& arm, double k1, double k3, const Eval14& e, int grasp_case,
                  const Eigen::Vector2d& dk2, const Eigen::Vector2d& ds2) {
  CaseMiss miss;
  const Range& kr = arm.section(1).kappa;
  const Range& sr = arm.section(1).length;
  const double w1 = std::max(arm.section(0).kappa.width(), 1e-12);
  const double w2 = std::max(kr.width(), 1e-12), ws = std::max(sr.width(), 1e-12);
  auto add = [&miss](double v, const Eigen::Vector2d& g) {
    miss.value[miss.count] = v;
    miss.grad[miss.count] = g;
    ++miss.count;
  };
  auto range = [&add](double v, const Range& rg, double w, const Eigen::Vector2d& g) {
    const double inset = 1e-3 * w, lo = rg.min + inset, hi = rg.max - inset;
    if (v < lo) add((v - lo) / w, g / w);
    if (v > hi) add((v - hi) / w, g / w);
  };
  const double k2 = e.kappa2, eps1 = 1e-3 * w1, eps2 = 1e-3 * w2;
  range(k2, kr, w2, dk2);
  if (e.has_arc) range(e.s2, sr, ws, ds2);
  const bool external12 = grasp_case <= 2, external23 = grasp_case % 2 == 1;
  const double side3 = k3 > 0.0 ? 1.0 : -1.0;
  const Eigen::Vector2d dk1(1.0, 0.0);
  if (external23 && k2 * side3 > 0.0) add(k2 / w2, dk2 / w2);
  if (!external23 && k2 * side3 < eps2) add((k2 - eps2 * side3) / w2, dk2 / w2);
  const double side2 = k2 >= 0.0 ? 1.0 : -1.0;
  if (external12 && k1 * k2 > 0.0) add(k1 / w1, dk1 / w1);
  if (!external12) {
    if (k1 * side2 < eps1) {
      add((k1 - eps1 * side2) / w1, dk1 / w1);
    } else if (std::abs(k1) > std::abs(k2)) {
      add((std::abs(k1) - std::abs(k2)) / w1, (side2 * dk1 - side2 * dk2) / w1);
    }
  }
  return miss;
}

// Gauss-Newton (damped) on caseMiss from (k1, s1), inside section 1's box: a thin feasible
// set (a sliver between level curves of kappa2 and s2, or along a sign change) that cell
// centres keep missing is reached in a few steps from a nearby centre. Finite differences
// of steps (step_k, step_s); spends `budget`.
bool polishTowardsCase(const Arm& arm, const ObjectCircle& cir, double sigma, int grasp_case,
                       double k1, double s1, double step_k, double step_s, double tol, int* budget,
                       double* out_k1, double* out_s1) {
  const Range& k1r = arm.section(0).kappa;
  const Range& s1r = arm.section(0).length;
  const double k3 = -sigma / cir.radius;
  for (int iter = 0; iter < 8 && *budget >= 3; ++iter) {
    *budget -= 3;
    const Eval14 e = evaluate14(arm, cir, k1, s1, sigma, tol, nullptr, true);
    if (!e.has_arc) return false;
    if (e.status == Status::kOk && e.grasp_case == grasp_case) {
      *out_k1 = k1;
      *out_s1 = s1;
      return true;
    }
    const double dk = k1 + step_k <= k1r.max ? step_k : -step_k;
    const double ds = s1 + step_s <= s1r.max ? step_s : -step_s;
    const Eval14 ek = evaluate14(arm, cir, k1 + dk, s1, sigma, tol, nullptr, true);
    const Eval14 es = evaluate14(arm, cir, k1, s1 + ds, sigma, tol, nullptr, true);
    if (!ek.has_arc || !es.has_arc) return false;
    const Eigen::Vector2d dk2((ek.kappa2 - e.kappa2) / dk, (es.kappa2 - e.kappa2) / ds);
    const Eigen::Vector2d ds2((ek.s2 - e.s2) / dk, (es.s2 - e.s2) / ds);
    const CaseMiss miss = caseMiss(arm, k1, k3, e, grasp_case, dk2, ds2);
    if (miss.count == 0) return false;  // in range but for the coupled limits: no direction
    Eigen::Matrix2d jtj = Eigen::Matrix2d::Zero();
    Eigen::Vector2d jtf = Eigen::Vector2d::Zero();
    for (int i = 0; i < miss.count; ++i) {
      jtj += miss.grad[i] * miss.grad[i].transpose();
      jtf += miss.grad[i] * miss.value[i];
    }
    jtj.diagonal().array() += 1e-9 * jtj.trace() + 1e-300;
    const double det = jtj(0, 0) * jtj(1, 1) - jtj(0, 1) * jtj(1, 0);
    if (!(std::abs(det) > 0.0)) return false;
    const Eigen::Vector2d delta = -Eigen::Vector2d(jtj(1, 1) * jtf.x() - jtj(0, 1) * jtf.y(),
                                                   jtj(0, 0) * jtf.y() - jtj(1, 0) * jtf.x()) /
                                  det;
    if (!delta.allFinite()) return false;
    k1 = std::clamp(k1 + delta.x(), k1r.min, k1r.max);
    s1 = std::clamp(s1 + delta.y(), s1r.min, s1r.max);
  }
  return false;
}

// What the probes saw of one case, for the reason when it is infeasible.
struct CaseStats {
  int classified = 0, kappa_ok = 0, length_ok = 0, unresolved = 0;
  double k2_lo = kInf, k2_hi = -kInf, s2_lo = kInf, s2_hi = -kInf;
  void add(const Eval14& e) {
    ++classified;
    k2_lo = std::min(k2_lo, e.kappa2);
    k2_hi = std::max(k2_hi, e.kappa2);
    if (e.status == Status::kKappa2) return;
    ++kappa_ok;
    s2_lo = std::min(s2_lo, e.s2);
    s2_hi = std::max(s2_hi, e.s2);
    if (e.status != Status::kLength2) ++length_ok;
  }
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
  struct Box {
    int sheet, level;
    unsigned mask;       // cases the cell may hold
    unsigned delegated;  // cases its four children serve instead
    double k1c, s1c, hk, hs;
    Eval14 centre;
    float miss[4];  // how far the centre is from being a grasp of each case (when queued)
  };
  std::vector<Box> boxes;
  boxes.reserve(static_cast<size_t>(32 * g * g + 64));
  CaseStats stats[4];
  std::vector<TangentFamily::Corner> corners[4];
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
    Box& b = boxes[index];
    if (b.centre.status >= Status::kNoCase) {
      const double k3 = (b.sheet == 0 ? -1.0 : 1.0) / r;
      b.miss[c] =
          static_cast<float>(caseMiss(*arm, b.k1c, k3, b.centre, c + 1, no_grad, no_grad).total());
    }
    queue[c].push_back(index);
    std::push_heap(queue[c].begin(), queue[c].end(), nearer(c));
  };
  auto probe = [&](int sheet, int level, double k1c, double s1c, double hk, double hs,
                   unsigned parent_mask) {
    --budget;
    const double sigma = sheet == 0 ? 1.0 : -1.0;
    const CellProbe p = probeCell(*arm, cir, sigma, k1c, s1c, hk, hs, o.tolerance);
    const Eval14& e = p.centre;
    if (e.status == Status::kInside) any_inside = true;
    if (e.grasp_case > 0) {
      stats[e.grasp_case - 1].add(e);
      if (e.status == Status::kOk) {
        corners[e.grasp_case - 1].push_back({sheet, k1c, s1c});
        found |= 1u << (e.grasp_case - 1);
      }
    }
    const unsigned mask = p.mask & parent_mask;
    if (mask == 0u) return;
    boxes.push_back({sheet, level, mask, 0u, k1c, s1c, hk, hs, e, {1.0f, 1.0f, 1.0f, 1.0f}});
    if (!queued) return;
    for (int c = 0; c < 4; ++c) {
      if (((mask & ~found) >> c) & 1u) enqueue(boxes.size() - 1, c);
    }
  };
  // About g x g cells to start, shaped so that both sides widen the bounds alike: what a
  // side adds to section 1's tip motion (rho_p) and, at a lever of 0.4 m, its turn.
  const double s_max = sec1.length.max;
  const double widen_k = sec1.kappa.width() * (0.5 * s_max * s_max + 0.4 * s_max);
  const double widen_s = sec1.length.width() * (1.0 + 0.4 * sec1.kappa.maxAbs());
  const double aspect = widen_k > 0.0 && widen_s > 0.0 ? std::sqrt(widen_k / widen_s) : 1.0;
  const int gk = std::clamp(static_cast<int>(std::lround(g * aspect)), 1, 4 * g);
  const int gs = std::clamp(static_cast<int>(std::lround(g / aspect)), 1, 4 * g);
  const double hk0 = 0.5 * sec1.kappa.width() / gk, hs0 = 0.5 * sec1.length.width() / gs;
  for (int sheet = 0; sheet < 2; ++sheet) {
    if (!sheet_problem[sheet].empty()) continue;
    for (int i = 0; i < gk; ++i) {
      for (int j = 0; j < gs; ++j) {
        probe(sheet, 0, sec1.kappa.min + hk0 * (2 * i + 1), sec1.length.min + hs0 * (2 * j + 1),
              hk0, hs0, 0xfu);
      }
    }
  }
  auto split = [&](size_t index, unsigned mask) {
    boxes[index].delegated = mask;
    const Box b = boxes[index];
    const double hk = 0.5 * b.hk, hs = 0.5 * b.hs;
    for (int q = 0; q < 4; ++q) {
      probe(b.sheet, b.level + 1, b.k1c + (q < 2 ? -hk : hk), b.s1c + (q % 2 == 0 ? -hs : hs), hk,
            hs, mask);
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
    const Box b = boxes[index];
    if (b.delegated != 0u || b.level >= o.refine_depth) continue;
    const int before = budget;
    if (b.level > cover && polished[c] < kPolishesPerCase) {
      ++polished[c];
      double k1, s1;
      if (polishTowardsCase(*arm, cir, b.sheet == 0 ? 1.0 : -1.0, c + 1, b.k1c, b.s1c,
                            1e-3 * b.hk + 1e-9, 1e-3 * b.hs + 1e-12, o.tolerance, &budget, &k1,
                            &s1)) {
        corners[c].push_back({b.sheet, k1, s1});
        found |= 1u << c;
      }
    }
    const unsigned mask = b.mask & ~found;
    if (mask != 0u) split(index, mask);
    spent[c] += before - budget;
  }
  // Each case's cells are the leaves of its own splits: disjoint, so rejection sampling
  // stays uniform in (kappa1, s1).
  for (const Box& b : boxes) {
    const unsigned mask = b.mask & ~b.delegated;
    if (mask == 0u) continue;
    ParameterCell cell;
    cell.sheet = b.sheet;
    cell.lo = {b.k1c - b.hk, b.s1c - b.hs, s3[b.sheet].min};
    cell.hi = {b.k1c + b.hk, b.s1c + b.hs, s3[b.sheet].max};
    cell.weight = std::max(2.0 * b.hk, 1e-300) * std::max(2.0 * b.hs, 1e-300) *
                  std::max(s3[b.sheet].width(), 1e-300);
    for (int c = 0; c < 4; ++c) {
      if ((mask >> c) & 1u) cells[c].push_back(cell);
    }
  }
  for (int c = 0; c < 4; ++c) {
    CaseReport report;
    report.grasp_case = c + 1;
    CaseStats& st = stats[c];
    std::vector<TangentFamily::Corner>& pts = corners[c];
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
        const Eval14 e = evaluate14(*arm, cir, k1, s1, cell.sheet == 0 ? 1.0 : -1.0, o.tolerance);
        if (e.status == Status::kOk && e.grasp_case == c + 1) pts.push_back({cell.sheet, k1, s1});
      }
    }
    if (!pts.empty()) {
      if (cells[c].empty()) {  // only where rounding kept no cell: the points are the family
        for (const auto& pt : pts) {
          ParameterCell cell;
          cell.sheet = pt.sheet;
          cell.lo = {pt.k1, pt.s1, s3[pt.sheet].min};
          cell.hi = {pt.k1, pt.s1, s3[pt.sheet].max};
          cells[c].push_back(cell);
        }
      }
      report.feasible = true;
      report.families.push_back(std::make_shared<TangentFamily>(
          c + 1, arm, cir, o, s3, std::move(cells[c]), std::move(pts)));
    } else if (!sheet_problem[0].empty() && !sheet_problem[1].empty()) {
      report.reason =
          "clockwise wrap: " + sheet_problem[0] + "; counter-clockwise wrap: " + sheet_problem[1];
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
