#include <catch2/catch.hpp>
#include <random>

#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/kinematics/PlanarKinematics.h"
#include "cgrasp/physics/MujocoModel.h"

using namespace cgrasp;

namespace {
Scene emptyScene() {
  Scene scene(loadArm("octarm"));
  scene.objects.push_back(SceneObject::makeCircle("far", {3.0, 3.0}, 0.05));
  scene.target = "far";
  return scene;
}
}  // namespace

TEST_CASE("the contact-free model holds every section tip within 1 mm of the kinematics") {
  const Scene scene = emptyScene();
  std::mt19937_64 rng(3);
  const Arm& arm = scene.arm;
  for (int trial = 0; trial < 12; ++trial) {
    Configuration q(3);
    for (int i = 0; i < 3; ++i) {
      const SectionSpec& s = arm.section(i);
      q.kappa[i] = std::uniform_real_distribution<double>(s.kappa.min, s.kappa.max)(rng);
      q.length[i] = std::uniform_real_distribution<double>(s.length.min, s.length.max)(rng);
    }
    // Start elsewhere and let the servos carry the arm to q.
    const Configuration start = arm.midConfiguration();
    MujocoModel model(scene, {start, q});
    model.setArmTarget(q);
    while (model.time() < 2.5) model.step();
    const auto vertices = model.armVertices();
    const auto tips = planarTips(q);
    const int n = model.linksPerSection();
    for (int i = 1; i <= 3; ++i) {
      const Eigen::Vector3d& v = vertices[static_cast<size_t>(i * n)];
      const Eigen::Vector2d tip = tips[static_cast<size_t>(i)].point;
      INFO("trial " << trial << " section " << i);
      REQUIRE(std::hypot(v.x() - tip.x(), v.z() - tip.y()) < 1e-3);
      REQUIRE(std::abs(v.y()) < 1e-3);  // the stage holds the arm's weight
    }
    const Configuration measured = model.armConfiguration();
    for (int i = 0; i < 3; ++i) {
      REQUIRE(measured.kappa[i] == Approx(q.kappa[i]).margin(0.01));
      REQUIRE(measured.length[i] == Approx(q.length[i]).margin(1e-3));
    }
  }
}
