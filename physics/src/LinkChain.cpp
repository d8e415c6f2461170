#include "cgrasp/physics/LinkChain.h"

#include <algorithm>
#include <limits>

#include "cgrasp/common/InputError.h"
#include "cgrasp/kinematics/PlanarKinematics.h"
#include "cgrasp/kinematics/Sinc.h"

namespace cgrasp {

LinkChainPose linkChainPose(const Configuration& q, int links_per_section) {
  if (links_per_section < 2) {
    throw InputError("links per section: expected at least 2, got " +
                     std::to_string(links_per_section));
  }
  const int n = links_per_section;
  LinkChainPose chain;
  chain.hinge.reserve(static_cast<size_t>(q.sections() * n));
  chain.chord.reserve(static_cast<size_t>(q.sections() * n));
  double carried = 0.0;  // the previous section's last half turn
  for (int i = 0; i < q.sections(); ++i) {
    const double delta = q.kappa[i] * q.length[i] / n;
    const double chord = q.length[i] / n * sinc(0.5 * delta);
    for (int j = 0; j < n; ++j) {
      chain.hinge.push_back(j == 0 ? carried + 0.5 * delta : delta);
      chain.chord.push_back(chord);
    }
    carried = 0.5 * delta;
  }
  return chain;
}

Configuration configurationOfChain(const LinkChainPose& chain, int sections,
                                   int links_per_section) {
  const int n = links_per_section;
  Configuration q(sections);
  for (int i = 0; i < sections; ++i) {
    double turn = 0.0, chords = 0.0;
    for (int j = 0; j < n; ++j) {
      const auto k = static_cast<size_t>(i * n + j);
      if (j > 0) turn += chain.hinge[k];
      chords += chain.chord[k];
    }
    const double delta = turn / (n - 1);
    q.length[i] = chords / sinc(0.5 * delta);
    q.kappa[i] = n * delta / q.length[i];
  }
  return q;
}

std::vector<double> shortestChords(const std::vector<Configuration>& path, int links_per_section) {
  if (path.empty()) throw InputError("path: no configurations");
  const int n = links_per_section;
  std::vector<double> out(static_cast<size_t>(path.front().sections()),
                          std::numeric_limits<double>::infinity());
  auto visit = [&](const Configuration& q) {
    for (int i = 0; i < q.sections(); ++i) {
      const double chord = q.length[i] / n * sinc(0.5 * q.kappa[i] * q.length[i] / n);
      out[static_cast<size_t>(i)] = std::min(out[static_cast<size_t>(i)], chord);
    }
  };
  visit(path.front());
  constexpr int kSamples = 16;  // per segment; the chord is smooth along it
  for (size_t w = 1; w < path.size(); ++w) {
    for (int k = 1; k <= kSamples; ++k)
      visit(interpolate(path[w - 1], path[w], double(k) / kSamples));
  }
  return out;
}

std::vector<Eigen::Vector2d> chainVertices(const LinkChainPose& chain) {
  std::vector<Eigen::Vector2d> out{Eigen::Vector2d::Zero()};
  double heading = 0.0;
  for (size_t k = 0; k < chain.hinge.size(); ++k) {
    heading += chain.hinge[k];
    out.push_back(out.back() + chain.chord[k] * tangentAt(heading));
  }
  return out;
}

}  // namespace cgrasp
