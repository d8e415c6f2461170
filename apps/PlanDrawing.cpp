#include "PlanDrawing.h"

#include <algorithm>

#include "ArmDrawing.h"
#include "SceneDrawing.h"
#include "cgrasp/kinematics/PlanarKinematics.h"

namespace cgrasp::cli {

void drawPlanFigure(const std::string& file, const Scene& scene, const PlanResult& result,
                    const std::string& title) {
  SvgCanvas canvas(2, 1, 460.0);
  std::vector<Eigen::Vector2d> backbone;
  for (size_t i = 0; i + 1 < result.path.size(); ++i) {
    for (int k = 0; k <= 10; ++k) {
      for (const auto& p :
           planarBackbone(interpolate(result.path[i], result.path[i + 1], k / 10.0), 4)) {
        backbone.push_back(p.point);
      }
    }
  }
  const auto [centre, half] = sceneWindow(scene, backbone);
  canvas.beginPanel(0, centre, half, title);
  drawSceneObjects(canvas, scene);
  for (const auto& c : result.circles) drawObjectCircle(canvas, c);
  // Snapshots along the interpolated path, faint to full as in the paper's Figs. 12, 14.
  const int snapshots = 8;
  for (int k = 0; k <= snapshots; ++k) {
    const double u = static_cast<double>(k) / snapshots * (result.path.size() - 1);
    const size_t i = std::min(static_cast<size_t>(u), result.path.size() - 2);
    const Configuration q = interpolate(result.path[i], result.path[i + 1], u - i);
    drawArm(canvas, scene.arm, q, k == snapshots ? 1.0 : 0.15 + 0.5 * k / snapshots);
  }
  const ObjectCircle& c = result.circles.front();
  canvas.beginPanel(1, c.center, std::max(0.2, 2.2 * c.radius),
                    "grasping configuration: case " + std::to_string(result.grasp_case));
  drawSceneObjects(canvas, scene);
  for (const auto& circle : result.circles) drawObjectCircle(canvas, circle);
  drawArm(canvas, scene.arm, result.path.back());
  canvas.save(file);
}

}  // namespace cgrasp::cli
