#include <catch2/catch.hpp>
#include <random>

#include "cgrasp/common/InputError.h"
#include "cgrasp/goals/ObjectCircle.h"
#include "cgrasp/goals/TangentPairs.h"

using namespace cgrasp;
using V = Eigen::Vector2d;

namespace {
bool enclosesAll(const ObjectCircle& c, const std::vector<V>& p, double tol) {
  for (const auto& v : p) {
    if (!encloses(c, v, tol)) return false;
  }
  return true;
}

// O(n^4) reference: the smallest pair or triple circle that encloses every point.
ObjectCircle bruteForceMec(const std::vector<V>& p) {
  ObjectCircle best{V::Zero(), std::numeric_limits<double>::infinity()};
  const size_t n = p.size();
  auto consider = [&](const ObjectCircle& c) {
    if (c.radius < best.radius && enclosesAll(c, p, 1e-10)) best = c;
  };
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      consider({0.5 * (p[i] + p[j]), 0.5 * (p[i] - p[j]).norm()});
      for (size_t k = j + 1; k < n; ++k) {
        const V b = p[j] - p[i], c = p[k] - p[i];
        const double d = 2.0 * (b.x() * c.y() - b.y() * c.x());
        if (std::abs(d) < 1e-14) continue;
        const V o((c.y() * b.squaredNorm() - b.y() * c.squaredNorm()) / d,
                  (b.x() * c.squaredNorm() - c.x() * b.squaredNorm()) / d);
        consider({p[i] + o, o.norm()});
      }
    }
  }
  return best;
}

std::vector<V> randomPolygon(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const V centre(0.5 * u(rng), 0.6 + 0.2 * u(rng));
  std::vector<V> p;
  for (int i = 0; i < n; ++i) p.push_back(centre + 0.15 * V(u(rng), u(rng)));
  return p;
}
}  // namespace

TEST_CASE("minimum enclosing circle matches brute force on random polygons") {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 3 + trial % 25;
    const auto p = randomPolygon(rng, n);
    const ObjectCircle fast = minimumEnclosingCircle(p);
    const ObjectCircle ref = bruteForceMec(p);
    INFO("trial " << trial << " n " << n);
    CHECK(std::abs(fast.radius - ref.radius) <= 1e-9);
    CHECK((fast.center - ref.center).norm() <= 1e-7);
    CHECK(enclosesAll(fast, p, 1e-12));
  }
}

TEST_CASE("minimum enclosing circle is robust to duplicate and collinear vertices") {
  // A square with every vertex repeated and edge midpoints (collinear runs).
  std::vector<V> p;
  for (const V& v :
       {V(0, 0), V(0.5, 0), V(1, 0), V(1, 0.5), V(1, 1), V(0.5, 1), V(0, 1), V(0, 0.5)}) {
    p.push_back(v);
    p.push_back(v);
  }
  const ObjectCircle c = minimumEnclosingCircle(p);
  CHECK((c.center - V(0.5, 0.5)).norm() <= 1e-12);
  CHECK(c.radius == Approx(std::sqrt(0.5)).epsilon(1e-12));
  // Result does not depend on vertex order (deterministic and unique).
  std::vector<V> reversed(p.rbegin(), p.rend());
  CHECK((minimumEnclosingCircle(reversed).center - c.center).norm() <= 1e-12);
  // Obtuse triangle: the longest side is the diameter.
  const ObjectCircle t = minimumEnclosingCircle({V(0, 0), V(2, 0), V(1, 0.2)});
  CHECK((t.center - V(1, 0)).norm() <= 1e-12);
  CHECK(t.radius == Approx(1.0));
}

TEST_CASE("degenerate polygons are input errors") {
  CHECK_THROWS_AS(minimumEnclosingCircle({V(0, 0), V(1, 0)}), InputError);
  CHECK_THROWS_AS(minimumEnclosingCircle({V(0, 0), V(0, 0), V(0, 0)}), InputError);
  CHECK_THROWS_AS(minimumEnclosingCircle({V(0, 0), V(1, 1), V(1, 1), V(0, 0)}), InputError);
  CHECK_THROWS_AS(minimumEnclosingCircle({V(0, 0), V(1, 1), V(2, 2), V(3, 3)}), InputError);
  CHECK_THROWS_AS(minimumEnclosingCircle({V(0, 0), V(1, 0), V(std::nan(""), 1)}), InputError);
  CHECK_THROWS_WITH(minimumEnclosingCircle({V(0, 0), V(1, 0), V(2, 0)}),
                    Catch::Contains("zero area"));
  CHECK_NOTHROW(minimumEnclosingCircle({V(0, 0), V(1, 0), V(0, 1e-3)}));
}

TEST_CASE("tangent pairs are internally tangent at v1 and pass through v2") {
  std::mt19937 rng(11);
  int total = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const auto p = randomPolygon(rng, 4 + trial % 12);
    const ObjectCircle mec = minimumEnclosingCircle(p);
    const auto bounding = tangentPairs(p, mec);
    const auto all = tangentPairs(p, mec, TangentPairRule::kAll);
    CHECK(all.size() >= bounding.size());
    for (const auto* list : {&bounding, &all}) {
      for (const TangentPair& t : *list) {
        ++total;
        CHECK((t.cir1.center - mec.center).norm() == 0.0);
        CHECK(std::abs((t.v1 - mec.center).norm() - mec.radius) <= 1e-9 * mec.radius);
        CHECK(std::abs((t.cir2.center - t.cir1.center).norm() - (t.cir1.radius - t.cir2.radius)) <=
              1e-9);
        CHECK(std::abs((t.v1 - t.cir2.center).norm() - t.cir2.radius) <= 1e-9);
        CHECK(std::abs((t.v2 - t.cir2.center).norm() - t.cir2.radius) <= 1e-9);
        CHECK(t.cir2.radius < t.cir1.radius);
        // centre on segment v1-c1
        const V u = (mec.center - t.v1) / mec.radius;
        CHECK(std::abs((t.cir2.center - t.v1).dot(u) - t.cir2.radius) <= 1e-12);
      }
    }
    for (const TangentPair& t : bounding) {
      // Bounding rule: every vertex strictly on v2's side lies inside cir2.
      const V u = (mec.center - t.v1) / mec.radius;
      auto side = [&](const V& v) {
        const V d = v - t.v1;
        return u.x() * d.y() - u.y() * d.x();
      };
      const double s2 = side(t.v2);
      for (const V& v : p) {
        if (side(v) * s2 > 1e-9 * mec.radius * mec.radius) CHECK(encloses(t.cir2, v, 1e-9));
      }
    }
  }
  CHECK(total > 50);
}

TEST_CASE("tangent pairs of an obtuse triangle and an acute one") {
  // Obtuse: MEC through the long side's ends; each end gives one pair through the apex.
  const std::vector<V> obtuse{V(0, 0), V(2, 0), V(1.3, 0.4)};
  const auto pairs = tangentPairs(obtuse);
  REQUIRE(pairs.size() == 2);
  for (const auto& t : pairs) CHECK(t.v2_index == 2);
  // Acute: every vertex is on the circumcircle; no vertex inside, so no pair.
  CHECK(tangentPairs({V(0, 0), V(1, 0), V(0.5, 0.8)}).empty());
  // A vertex of cir1 on v2's side blocks that side.
  const std::vector<V> blocked{V(-1, 0), V(1, 0), V(0, 1), V(0.2, 0.5)};
  for (const auto& t : tangentPairs(blocked)) {
    const V u = (V(0, 0) - t.v1);
    const V d = V(0, 1) - t.v1;
    const V d2 = t.v2 - t.v1;
    CHECK((u.x() * d.y() - u.y() * d.x()) * (u.x() * d2.y() - u.y() * d2.x()) <= 1e-12);
  }
}
