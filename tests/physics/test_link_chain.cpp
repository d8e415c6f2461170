#include <catch2/catch.hpp>
#include <random>

#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/kinematics/PlanarKinematics.h"
#include "cgrasp/physics/LinkChain.h"
#include "validity/RandomScenes.h"

using namespace cgrasp;

TEST_CASE("the link chain's section tips are the forward kinematics' tips") {
  const Arm arm = loadArm("octarm");
  std::mt19937 rng(7);
  for (int n : {2, 3, 10, 15}) {
    for (int trial = 0; trial < 200; ++trial) {
      Configuration q = test::randomConfiguration(arm, rng);
      if (trial == 0) q.kappa[0] = 0.0;  // straight: the sinc form, no special case
      const LinkChainPose chain = linkChainPose(q, n);
      const auto vertices = chainVertices(chain);
      const auto tips = planarTips(q);
      REQUIRE(vertices.size() == static_cast<size_t>(3 * n + 1));
      for (int i = 1; i <= 3; ++i) {
        INFO("n " << n << " trial " << trial << " section " << i);
        REQUIRE((vertices[static_cast<size_t>(i * n)] - tips[static_cast<size_t>(i)].point).norm() <
                1e-12);
      }
      // Every vertex lies on its section's arc (the chords are inscribed).
      for (int k = 0; k <= 3 * n; ++k) {
        const int i = std::min(k / n, 2);
        const double u = (k - i * n) * q.length[i] / n;
        const Eigen::Vector2d on_arc = planarPointOnSection(q, i, u).point;
        REQUIRE((vertices[static_cast<size_t>(k)] - on_arc).norm() < 1e-12);
      }
      const Configuration back = configurationOfChain(chain, 3, n);
      for (int i = 0; i < 3; ++i) {
        REQUIRE(back.kappa[i] == Approx(q.kappa[i]).margin(1e-10));
        REQUIRE(back.length[i] == Approx(q.length[i]).margin(1e-12));
      }
    }
  }
}

TEST_CASE("a quarter circle of two links, by hand") {
  // kappa 1/R with s = pi R / 2: two chords each turning pi/4, of length 2 R sin(pi/8).
  const double r = 0.4, s = 3.14159265358979323846 * r / 2.0;
  const Configuration q({1.0 / r, 0.0, 0.0}, {s, 0.1, 0.1});
  const LinkChainPose chain = linkChainPose(q, 2);
  REQUIRE(chain.hinge[0] == Approx(3.14159265358979323846 / 8));
  REQUIRE(chain.hinge[1] == Approx(3.14159265358979323846 / 4));
  REQUIRE(chain.hinge[2] == Approx(3.14159265358979323846 / 8));  // the carried half turn
  REQUIRE(chain.hinge[3] == Approx(0.0).margin(1e-15));
  REQUIRE(chain.chord[0] == Approx(2.0 * r * std::sin(3.14159265358979323846 / 8)));
  // The tip of a quarter circle turning towards -x from +z: (-R, R).
  const auto v = chainVertices(chain);
  REQUIRE(v[2].x() == Approx(-r));
  REQUIRE(v[2].y() == Approx(r));
  REQUIRE_THROWS(linkChainPose(q, 1));
}
