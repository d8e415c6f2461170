#include "SceneDrawing.h"

namespace cgrasp::cli {

void drawSceneObjects(SvgCanvas& canvas, const Scene& scene) {
  for (const SceneObject& o : scene.objects) {
    SvgStyle style;
    const bool target = o.id == scene.target;
    style.stroke = target ? "#d9822b" : "#555555";
    style.fill = target ? "#f7d9b5" : "#d0d0d0";
    style.width = 1.2;
    if (o.kind == SceneObject::Kind::Circle) {
      canvas.circle(o.center, o.radius, style);
    } else {
      canvas.polygon(o.outline(), style);
    }
    const auto box = o.bounds();
    canvas.label({box.second.x() + 0.01, box.second.y()}, o.id, style.stroke);
  }
}

void drawObjectCircle(SvgCanvas& canvas, const ObjectCircle& circle) {
  SvgStyle style;
  style.stroke = "#2ca02c";
  style.dashed = true;
  style.width = 1.0;
  canvas.circle(circle.center, circle.radius, style);
}

std::pair<Eigen::Vector2d, double> sceneWindow(const Scene& scene,
                                               const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d lo(-0.1, -0.05), hi(0.1, 0.1);
  for (const SceneObject& o : scene.objects) {
    const auto box = o.bounds();
    lo = lo.cwiseMin(box.first);
    hi = hi.cwiseMax(box.second);
  }
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double margin = 0.08;
  return {0.5 * (lo + hi), 0.5 * (hi - lo).maxCoeff() + margin};
}

}  // namespace cgrasp::cli
