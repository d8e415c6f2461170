#include "cgrasp/state_spaces/ContinuumStateSpace.h"

#include <cmath>

#include "cgrasp/kinematics/MotionBounds.h"
#include "cgrasp/kinematics/PlanarKinematics.h"
#include "cgrasp/kinematics/SpatialKinematics.h"

namespace cgrasp {

namespace ob = ompl::base;

ContinuumStateSpace::ContinuumStateSpace(const Arm& arm)
    : RealVectorStateSpace(0), arm_(arm), stride_(arm.isSpatial() ? 3U : 2U) {
  setName("Continuum" + getName());
  const auto sens = globalSensitivities(arm_);
  for (int i = 0; i < arm_.sectionCount(); ++i) {
    const SectionSpec& sec = arm_.section(i);
    const SectionSensitivity& w = sens[static_cast<size_t>(i)];
    const std::string tag = std::to_string(i + 1);
    addDimension("kappa" + tag, w.kappa * sec.kappa.min, w.kappa * sec.kappa.max);
    scale_.push_back(w.kappa);
    addDimension("length" + tag, w.length * sec.length.min, w.length * sec.length.max);
    scale_.push_back(w.length);
    if (stride_ == 3) {
      const Range phi = sec.phi.value_or(Range{0.0, 0.0});
      addDimension("phi" + tag, w.phi * phi.min, w.phi * phi.max);
      scale_.push_back(w.phi);
    }
  }
}

double ContinuumStateSpace::kappa(const ob::State* state, int i) const {
  return state->as<StateType>()->values[kappaIndex(i)] / scale_[kappaIndex(i)];
}
double ContinuumStateSpace::length(const ob::State* state, int i) const {
  return state->as<StateType>()->values[lengthIndex(i)] / scale_[lengthIndex(i)];
}
double ContinuumStateSpace::phi(const ob::State* state, int i) const {
  if (stride_ < 3) return 0.0;
  return state->as<StateType>()->values[phiIndex(i)] / scale_[phiIndex(i)];
}
void ContinuumStateSpace::setKappa(ob::State* state, int i, double value) const {
  state->as<StateType>()->values[kappaIndex(i)] = value * scale_[kappaIndex(i)];
}
void ContinuumStateSpace::setLength(ob::State* state, int i, double value) const {
  state->as<StateType>()->values[lengthIndex(i)] = value * scale_[lengthIndex(i)];
}
void ContinuumStateSpace::setPhi(ob::State* state, int i, double value) const {
  if (stride_ < 3) return;
  state->as<StateType>()->values[phiIndex(i)] = value * scale_[phiIndex(i)];
}

Configuration ContinuumStateSpace::configuration(const ob::State* state) const {
  Configuration q(sectionCount());
  for (int i = 0; i < sectionCount(); ++i) {
    q.kappa[i] = kappa(state, i);
    q.length[i] = length(state, i);
    q.phi[i] = phi(state, i);
  }
  return q;
}

void ContinuumStateSpace::setConfiguration(ob::State* state, const Configuration& q) const {
  for (int i = 0; i < sectionCount(); ++i) {
    setKappa(state, i, q.kappa[i]);
    setLength(state, i, q.length[i]);
    setPhi(state, i, q.phi[i]);
  }
}

double ContinuumStateSpace::wrappedPhiDelta(const double* a, const double* b, int i) const {
  const unsigned j = phiIndex(i);
  return std::remainder((b[j] - a[j]) / scale_[j], 2.0 * M_PI) * scale_[j];
}

double ContinuumStateSpace::distance(const ob::State* a, const ob::State* b) const {
  if (stride_ < 3) return RealVectorStateSpace::distance(a, b);
  const double* x = a->as<StateType>()->values;
  const double* y = b->as<StateType>()->values;
  double sum = 0.0;
  for (int i = 0; i < sectionCount(); ++i) {
    const double dk = y[kappaIndex(i)] - x[kappaIndex(i)];
    const double ds = y[lengthIndex(i)] - x[lengthIndex(i)];
    const double dp = wrappedPhiDelta(x, y, i);
    sum += dk * dk + ds * ds + dp * dp;
  }
  return std::sqrt(sum);
}

void ContinuumStateSpace::interpolate(const ob::State* from, const ob::State* to, double t,
                                      ob::State* state) const {
  if (stride_ < 3) {
    RealVectorStateSpace::interpolate(from, to, t, state);
    return;
  }
  // `state` may alias `from` or `to`: read each coordinate pair before writing it.
  const double* x = from->as<StateType>()->values;
  const double* y = to->as<StateType>()->values;
  double* out = state->as<StateType>()->values;
  for (int i = 0; i < sectionCount(); ++i) {
    const double dphi = wrappedPhiDelta(x, y, i);
    for (unsigned j : {kappaIndex(i), lengthIndex(i)}) out[j] = x[j] + t * (y[j] - x[j]);
    out[phiIndex(i)] = x[phiIndex(i)] + t * dphi;
  }
  enforceBounds(state);
}

void ContinuumStateSpace::enforceBounds(ob::State* state) const {
  if (stride_ == 3) {
    double* v = state->as<StateType>()->values;
    for (int i = 0; i < sectionCount(); ++i) {
      const unsigned j = phiIndex(i);
      v[j] = std::remainder(v[j] / scale_[j], 2.0 * M_PI) * scale_[j];
    }
  }
  RealVectorStateSpace::enforceBounds(state);
}

void ContinuumStateSpace::registerProjections() {
  registerDefaultProjection(std::make_shared<TipPositionProjection>(this));
}

void ContinuumStateSpace::printState(const ob::State* state, std::ostream& out) const {
  out << "ContinuumState [";
  for (int i = 0; i < sectionCount(); ++i) {
    out << (i ? "; " : "") << "kappa" << i + 1 << "=" << kappa(state, i) << " length" << i + 1
        << "=" << length(state, i);
    if (stride_ == 3) out << " phi" << i + 1 << "=" << phi(state, i);
  }
  out << "]\n";
}

TipPositionProjection::TipPositionProjection(const ContinuumStateSpace* space)
    : ob::ProjectionEvaluator(space), space_(space) {}

unsigned int TipPositionProjection::getDimension() const {
  return space_->arm().isSpatial() ? 3U : 2U;
}

void TipPositionProjection::project(const ob::State* state,
                                    Eigen::Ref<Eigen::VectorXd> projection) const {
  const Configuration q = space_->configuration(state);
  if (space_->arm().isSpatial()) {
    projection = spatialTips(q).back().translation();
    return;
  }
  PlanarPose tips[kMaxSections + 1];
  planarTips(q, tips);
  projection = tips[q.sections()].point;
}

void TipPositionProjection::defaultCellSizes() {
  // Twenty cells across the reach: coarse enough for KPIECE's exterior cells to matter.
  cellSizes_.assign(getDimension(), 2.0 * space_->arm().maxTotalLength() / 20.0);
}

}  // namespace cgrasp
