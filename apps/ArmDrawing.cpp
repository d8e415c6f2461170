#include "ArmDrawing.h"

#include "cgrasp/kinematics/PlanarKinematics.h"

namespace cgrasp::cli {

void drawArm(SvgCanvas& canvas, const Arm& arm, const Configuration& q, double opacity) {
  PlanarPose base;
  for (int i = 0; i < q.sections(); ++i) {
    std::vector<Eigen::Vector2d> points;
    const int n = 40;
    for (int k = 0; k <= n; ++k)
      points.push_back(advance(base, q.kappa[i], q.length[i] * k / n).point);
    base = advance(base, q.kappa[i], q.length[i]);
    SvgStyle tube;  // the section's body at true scale
    tube.stroke = sectionColour(i);
    tube.opacity = 0.18 * opacity;
    tube.width = canvas.pixels(2.0 * arm.section(i).radius);
    canvas.polyline(points, tube);
    SvgStyle line;
    line.stroke = sectionColour(i);
    line.width = 2.0;
    line.opacity = opacity;
    canvas.polyline(points, line);
    canvas.dot(base.point, 2.5, sectionColour(i));
  }
  canvas.dot(Eigen::Vector2d::Zero(), 3.5, "black");
}

}  // namespace cgrasp::cli
