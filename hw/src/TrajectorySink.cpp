#include "cgrasp/hw/TrajectorySink.h"

#include <fstream>
#include <iomanip>

#include "cgrasp/common/InputError.h"

namespace cgrasp {

namespace {
std::ofstream openForWriting(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write trajectory file");
  out << std::setprecision(12);
  return out;
}

void list(std::ostream& out, const SectionVector& v) {
  out << '[';
  for (int i = 0; i < v.size(); ++i) out << (i ? ", " : "") << v[i];
  out << ']';
}
}  // namespace

void writeTrajectoryCsv(const Trajectory& trajectory, const std::string& path) {
  std::ofstream out = openForWriting(path);
  const int n = trajectory.points.empty() ? 0 : trajectory.points.front().q.sections();
  out << "time";
  for (int i = 1; i <= n; ++i) out << ",kappa" << i << ",length" << i << ",phi" << i;
  for (int i = 1; i <= n; ++i) out << ",kappa_rate" << i << ",length_rate" << i << ",phi_rate" << i;
  out << '\n';
  for (const auto& p : trajectory.points) {
    out << p.time;
    for (int i = 0; i < n; ++i)
      out << ',' << p.q.kappa[i] << ',' << p.q.length[i] << ',' << p.q.phi[i];
    for (int i = 0; i < n; ++i)
      out << ',' << p.rate.kappa[i] << ',' << p.rate.length[i] << ',' << p.rate.phi[i];
    out << '\n';
  }
  if (!out) throw InputError(path + ": cannot write trajectory file");
}

void writeTrajectoryJson(const Trajectory& trajectory, const std::string& path) {
  std::ofstream out = openForWriting(path);
  out << "{\"period\": " << trajectory.period << ", \"duration\": " << trajectory.duration()
      << ", \"waypoint_times\": [";
  for (size_t k = 0; k < trajectory.waypoint_times.size(); ++k)
    out << (k ? ", " : "") << trajectory.waypoint_times[k];
  out << "],\n \"points\": [";
  for (size_t k = 0; k < trajectory.points.size(); ++k) {
    const TrajectoryPoint& p = trajectory.points[k];
    out << (k ? ",\n  " : "\n  ") << "{\"time\": " << p.time << ", \"kappa\": ";
    list(out, p.q.kappa);
    out << ", \"length\": ";
    list(out, p.q.length);
    out << ", \"phi\": ";
    list(out, p.q.phi);
    out << ", \"kappa_rate\": ";
    list(out, p.rate.kappa);
    out << ", \"length_rate\": ";
    list(out, p.rate.length);
    out << ", \"phi_rate\": ";
    list(out, p.rate.phi);
    out << '}';
  }
  out << "]}\n";
  if (!out) throw InputError(path + ": cannot write trajectory file");
}

}  // namespace cgrasp
