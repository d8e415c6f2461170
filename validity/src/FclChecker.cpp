#include "cgrasp/validity/FclChecker.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <cmath>
#include <limits>

#include "cgrasp/common/InputError.h"
#include "cgrasp/validity/ArcCapsules.h"
#include "cgrasp/validity/ConvexDecomposition.h"

namespace cgrasp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// GJK distances overestimate by up to ~27 um at tolerance 1e-9 (shared FCL notes).
constexpr double kGjkDistanceSafety = 5e-5;
/// Obstacles are prisms this tall, centred on the table plane: far taller than any tube.
constexpr double kSolidHeight = 2.0;

fcl::CollisionRequestd collisionRequest() {
  fcl::CollisionRequestd request;
  request.num_max_contacts = 1;
  request.enable_contact = false;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  request.gjk_tolerance = 1e-9;
  return request;
}

fcl::DistanceRequestd distanceRequest() {
  fcl::DistanceRequestd request;
  request.enable_nearest_points = false;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  request.distance_tolerance = 1e-9;
  return request;
}

/// A capsule on the chord a -> b in the table plane: FCL's capsule axis is its local z.
fcl::Transform3d chordTransform(const ChordCapsule& c, double* length) {
  const Eigen::Vector2d d = c.b - c.a;
  *length = d.norm();
  const Eigen::Vector2d u = *length > 0.0 ? Eigen::Vector2d(d / *length) : Eigen::Vector2d(0, 1);
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  Eigen::Matrix3d r;
  // Columns: local x -> (u_z, 0, -u_x), local y -> up, local z -> the chord direction.
  r << u.y(), 0.0, u.x(), 0.0, 1.0, 0.0, -u.x(), 0.0, u.y();
  tf.linear() = r;
  const Eigen::Vector2d m = 0.5 * (c.a + c.b);
  tf.translation() = Eigen::Vector3d(m.x(), 0.0, m.y());
  return tf;
}

Box2 chordBox(const ChordCapsule& c) {
  Box2 b;
  b.extend(c.a);
  b.extend(c.b);
  return b;
}

/// FCL's collision result keeps a vector of contacts; one per thread, reused, so that a
/// hit does not allocate after the first.
fcl::CollisionResultd& threadResult() {
  thread_local fcl::CollisionResultd result;
  result.clear();
  return result;
}

}  // namespace

struct FclChecker::Solid {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  fcl::Transform3d transform = fcl::Transform3d::Identity();
  Box2 box;
};

struct FclChecker::Query {
  int sections = 0;
  PlanarPose tips[kMaxSections + 1];
  int count[kMaxSections] = {};
  ChordCapsule caps[kMaxSections][kMaxCapsulesPerSection];
  Box2 chord_boxes[kMaxSections][kMaxCapsulesPerSection];
  Box2 section_box[kMaxSections];  // chords only
  double kappa[kMaxSections] = {};
  double length[kMaxSections] = {};
  double max_sagitta[kMaxSections] = {};
};

FclChecker::FclChecker(Scene scene, FclCheckerOptions options)
    : CollisionChecker(std::move(scene)), options_(options) {
  const Scene& sc = this->scene();
  if (sc.arm.isSpatial()) {
    throw InputError(sc.source + ": arm: the capsule checker models planar arms");
  }
  if (!(options_.excess > 0.0) || !std::isfinite(options_.excess)) {
    throw InputError("excess: must be a positive number of metres");
  }
  target_ = sc.targetIndex();
  exact_target_ = std::make_unique<ExactPlanarChecker>(sc);
  for (const SceneObject& o : sc.objects) {
    std::vector<int> ids;
    auto add = [&](std::unique_ptr<Solid> s) {
      ids.push_back(static_cast<int>(solids_.size()));
      solids_.push_back(std::move(s));
    };
    if (o.kind == SceneObject::Kind::Circle) {
      auto s = std::make_unique<Solid>();
      s->geometry = std::make_shared<fcl::Cylinderd>(o.radius, kSolidHeight);
      Eigen::Matrix3d r;
      r << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // cylinder axis (local z) -> up (+y)
      s->transform.linear() = r;
      s->transform.translation() = Eigen::Vector3d(o.center.x(), 0.0, o.center.y());
      s->box.extend(o.center.array() - o.radius);
      s->box.extend(o.center.array() + o.radius);
      add(std::move(s));
    } else if (o.kind == SceneObject::Kind::Box) {
      auto s = std::make_unique<Solid>();
      s->geometry = std::make_shared<fcl::Boxd>(o.size.x(), kSolidHeight, o.size.y());
      const double c = std::cos(o.yaw), sn = std::sin(o.yaw);
      Eigen::Matrix3d r;
      r << c, 0, sn, 0, 1, 0, -sn, 0, c;  // right-handed yaw about +y
      s->transform.linear() = r;
      s->transform.translation() = Eigen::Vector3d(o.center.x(), 0.0, o.center.y());
      for (const auto& v : o.outline()) s->box.extend(v);
      add(std::move(s));
    } else {
      for (const auto& part : convexDecomposition(o.outline())) {
        auto s = std::make_unique<Solid>();
        const int n = static_cast<int>(part.size());
        auto vertices = std::make_shared<std::vector<Eigen::Vector3d>>();
        for (const auto& v : part) vertices->emplace_back(v.x(), -0.5 * kSolidHeight, v.y());
        for (const auto& v : part) vertices->emplace_back(v.x(), 0.5 * kSolidHeight, v.y());
        auto faces = std::make_shared<std::vector<int>>();
        faces->push_back(n);  // bottom
        for (int i = n - 1; i >= 0; --i) faces->push_back(i);
        faces->push_back(n);  // top
        for (int i = 0; i < n; ++i) faces->push_back(n + i);
        for (int i = 0; i < n; ++i) {  // sides
          const int j = (i + 1) % n;
          faces->insert(faces->end(), {4, i, j, n + j, n + i});
        }
        s->geometry = std::make_shared<fcl::Convexd>(vertices, n + 2, faces);
        for (const auto& v : part) s->box.extend(v);
        add(std::move(s));
      }
    }
    Box2 box;
    for (int id : ids) {
      box.extend(solids_[static_cast<size_t>(id)]->box.lo);
      box.extend(solids_[static_cast<size_t>(id)]->box.hi);
    }
    object_boxes_.push_back(box);
    object_solids_.push_back(std::move(ids));
  }
  for (auto& s : solids_) s->geometry->computeLocalAABB();
}

FclChecker::~FclChecker() = default;

int FclChecker::solidCount() const {
  return static_cast<int>(solids_.size());
}

void FclChecker::buildQuery(const Configuration& q, Query* query) const {
  query->sections = q.sections();
  planarTips(q, query->tips);
  for (int i = 0; i < q.sections(); ++i) {
    const int n =
        coverSection(query->tips[i], q.kappa[i], q.length[i], options_.excess, query->caps[i]);
    query->count[i] = n;
    query->kappa[i] = q.kappa[i];
    query->length[i] = q.length[i];
    Box2 section;
    for (int k = 0; k < n; ++k) {
      query->chord_boxes[i][k] = chordBox(query->caps[i][k]);
      section.extend(query->chord_boxes[i][k].lo);
      section.extend(query->chord_boxes[i][k].hi);
    }
    query->section_box[i] = section;
    query->max_sagitta[i] = n > 0 ? query->caps[i][0].sagitta : 0.0;
  }
}

bool FclChecker::sectionHitsObject(const Query& query, int i, int k) const {
  const double need = required(k, i);
  const double pad = need + query.max_sagitta[i];
  if (!query.section_box[i].inflated(pad).overlaps(object_boxes_[static_cast<size_t>(k)])) {
    return false;
  }
  const fcl::CollisionRequestd request = collisionRequest();
  for (int id : object_solids_[static_cast<size_t>(k)]) {
    const Solid& solid = *solids_[static_cast<size_t>(id)];
    if (!query.section_box[i].inflated(pad).overlaps(solid.box)) continue;
    for (int c = 0; c < query.count[i]; ++c) {
      const ChordCapsule& cap = query.caps[i][c];
      const double radius = need + cap.sagitta;
      if (!query.chord_boxes[i][c].inflated(radius).overlaps(solid.box)) continue;
      double length = 0.0;
      const fcl::Transform3d tf = chordTransform(cap, &length);
      const fcl::Capsuled capsule(radius, length);
      fcl::CollisionResultd& result = threadResult();
      if (fcl::collide(&capsule, tf, solid.geometry.get(), solid.transform, request, result) == 0) {
        continue;
      }
      if (k != target_) return true;
      // The capsule may exceed the tube by two sagittas: judge the target on the exact tube.
      const Arc arc = Arc::fromHeading(query.tips[i].point, query.tips[i].heading, query.kappa[i],
                                       query.length[i]);
      return exact_target_->objectDistance(arc, k) < need - kContactTolerance;
    }
  }
  return false;
}

bool FclChecker::sectionsTouch(const Query& query, int i, int j) const {
  const double ri = scene().arm.section(i).radius, rj = scene().arm.section(j).radius;
  const double reach = ri + rj + query.max_sagitta[i] + query.max_sagitta[j];
  if (!query.section_box[i].inflated(reach).overlaps(query.section_box[j])) return false;
  const fcl::CollisionRequestd request = collisionRequest();
  for (int a = 0; a < query.count[i]; ++a) {
    const ChordCapsule& ca = query.caps[i][a];
    const double ra = ri + ca.sagitta;
    const Box2 box_a = query.chord_boxes[i][a].inflated(ra);
    if (!box_a.inflated(rj + query.max_sagitta[j]).overlaps(query.section_box[j])) continue;
    double la = 0.0;
    const fcl::Transform3d tfa = chordTransform(ca, &la);
    const fcl::Capsuled capsule_a(ra, la);
    for (int b = 0; b < query.count[j]; ++b) {
      const ChordCapsule& cb = query.caps[j][b];
      const double rb = rj + cb.sagitta;
      if (!box_a.overlaps(query.chord_boxes[j][b].inflated(rb))) continue;
      double lb = 0.0;
      const fcl::Transform3d tfb = chordTransform(cb, &lb);
      const fcl::Capsuled capsule_b(rb, lb);
      fcl::CollisionResultd& result = threadResult();
      if (fcl::collide(&capsule_a, tfa, &capsule_b, tfb, request, result) > 0) return true;
    }
  }
  return false;
}

bool FclChecker::collides(const Configuration& q) const {
  // libccd asserts on coordinates far beyond the scene: never hand it such a query.
  if (!geometryDefined(q)) return true;
  Query query;
  buildQuery(q, &query);
  const int objects = static_cast<int>(object_solids_.size());
  for (int k = 0; k < objects; ++k) {
    for (int i = 0; i < query.sections; ++i) {
      if (sectionHitsObject(query, i, k)) return true;
    }
  }
  for (int i = 0; i < query.sections; ++i) {
    for (int j = i + 2; j < query.sections; ++j) {
      if (sectionsTouch(query, i, j)) return true;
    }
  }
  return false;
}

Margins FclChecker::margins(const Configuration& q) const {
  if (!geometryDefined(q)) return Margins{-kInf, -kInf, -kInf};
  Query query;
  buildQuery(q, &query);
  Margins m{kInf, kInf, kInf};
  const fcl::DistanceRequestd request = distanceRequest();
  const int objects = static_cast<int>(object_solids_.size());
  for (int k = 0; k < objects; ++k) {
    for (int i = 0; i < query.sections; ++i) {
      const double need = required(k, i);
      double& best = k == target_ ? m.target : m.objects;
      // Lower bound of this section's term: the backbone lies in its chord box grown by the
      // sagitta, and no term is below -need.
      const double box_gap = query.section_box[i]
                                 .inflated(query.max_sagitta[i])
                                 .distance(object_boxes_[static_cast<size_t>(k)]);
      if (std::max(box_gap - need, -need) >= best) continue;
      if (k == target_) {
        const Arc arc = Arc::fromHeading(query.tips[i].point, query.tips[i].heading, query.kappa[i],
                                         query.length[i]);
        m.target = std::min(m.target, exact_target_->objectDistance(arc, k) - need);
        continue;
      }
      for (int id : object_solids_[static_cast<size_t>(k)]) {
        const Solid& solid = *solids_[static_cast<size_t>(id)];
        for (int c = 0; c < query.count[i]; ++c) {
          const ChordCapsule& cap = query.caps[i][c];
          const double radius = need + cap.sagitta;
          // The box distance bounds the capsule's distance from below: skip what cannot win.
          // A capsule's term is its distance, or -need in contact: bound it from below.
          const double gap = query.chord_boxes[i][c].inflated(radius).distance(solid.box);
          if ((gap > 0.0 ? gap : -need) >= m.objects) continue;
          double length = 0.0;
          const fcl::Transform3d tf = chordTransform(cap, &length);
          const fcl::Capsuled capsule(radius, length);
          fcl::DistanceResultd result;
          const double d =
              fcl::distance(&capsule, tf, solid.geometry.get(), solid.transform, request, result);
          m.objects = std::min(m.objects, d > 0.0 ? d - kGjkDistanceSafety : -need);
        }
      }
    }
  }
  for (int i = 0; i < query.sections; ++i) {
    for (int j = i + 2; j < query.sections; ++j) {
      const double ri = scene().arm.section(i).radius, rj = scene().arm.section(j).radius;
      for (int a = 0; a < query.count[i]; ++a) {
        const ChordCapsule& ca = query.caps[i][a];
        const double ra = ri + ca.sagitta;
        double la = 0.0;
        const fcl::Transform3d tfa = chordTransform(ca, &la);
        const fcl::Capsuled capsule_a(ra, la);
        for (int b = 0; b < query.count[j]; ++b) {
          const ChordCapsule& cb = query.caps[j][b];
          const double rb = rj + cb.sagitta;
          const double gap =
              query.chord_boxes[i][a].inflated(ra).distance(query.chord_boxes[j][b].inflated(rb));
          if ((gap > 0.0 ? gap : -(ri + rj)) >= m.self) continue;
          double lb = 0.0;
          const fcl::Transform3d tfb = chordTransform(cb, &lb);
          const fcl::Capsuled capsule_b(rb, lb);
          fcl::DistanceResultd result;
          const double d = fcl::distance(&capsule_a, tfa, &capsule_b, tfb, request, result);
          m.self = std::min(m.self, d > 0.0 ? d - kGjkDistanceSafety : -(ri + rj));
        }
      }
    }
  }
  return m;
}

void FclChecker::evaluate(const Configuration& q, Evaluation* out) const {
  if (judgeWithoutGeometry(q, out)) return;
  Query query;
  buildQuery(q, &query);
  out->hit_objects.clear();
  out->limits = !withinLimits(q);
  out->self = false;
  const int objects = static_cast<int>(object_solids_.size());
  for (int k = 0; k < objects; ++k) {
    for (int i = 0; i < query.sections; ++i) {
      if (sectionHitsObject(query, i, k)) {
        out->hit_objects.push_back(k);
        break;
      }
    }
  }
  for (int i = 0; i < query.sections && !out->self; ++i) {
    for (int j = i + 2; j < query.sections && !out->self; ++j) {
      out->self = sectionsTouch(query, i, j);
    }
  }
  out->clearance = margins(q).min();
  out->valid = !out->limits && !out->self && out->hit_objects.empty();
}

}  // namespace cgrasp
