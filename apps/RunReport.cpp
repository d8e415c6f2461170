#include "RunReport.h"

#include <iomanip>
#include <sstream>

namespace cgrasp::cli {

ReportContent runReport(const RunRequest& request, const RunResult& r) {
  Scene scene = r.scene ? *r.scene : Scene(request.arm);
  if (!r.scene) {
    // Stopped before planning: show the detections around the arm where it is.
    scene.start = request.start;
    scene.objects = r.objects;
    scene.target = r.target;
  }
  ReportContent content(std::move(scene));
  for (const SceneObject& o : r.objects) {
    content.detected.push_back({o.id, o.outline(), o.id == r.target});
  }
  if (r.plan.status == PlanStatus::Exact) {
    content.grasp_case = r.plan.grasp_case;
    content.grasp_circles = r.plan.circles;
    content.path = r.plan.path;
  }
  // Every segment on the execution's clock: a halted one up to its halt, the arm held
  // (the page interpolates across the hold) until the next begins where the arm was.
  for (const ExecutedSegment& segment : r.segments) {
    const double end = segment.follow.outcome == FollowOutcome::kHalted
                           ? segment.follow.halted_at
                           : segment.trajectory.duration();
    for (const TimedConfiguration& p : timedConfigurations(segment.trajectory)) {
      if (p.time > end) break;
      if (!content.trajectory.empty() && segment.start + p.time <= content.trajectory.back().time)
        continue;
      content.trajectory.push_back({segment.start + p.time, p.q});
    }
    // The follower's clock starts before streaming; its first recorded state came with
    // the first setpoint (trajectory time 0), to within a control period.
    const std::vector<TrackedState>& recording = segment.follow.recording;
    const double origin = recording.empty() ? 0.0 : recording.front().time;
    for (const TrackedState& s : recording) {
      const double t = segment.start + s.time - origin;
      if (content.measured.empty() || t > content.measured.back().time)
        content.measured.push_back({t, s.measured});
    }
  }
  if (!r.segments.empty() && r.plan.status == PlanStatus::Exact) {
    const ExecutedSegment& last = r.segments.back();
    for (double t : last.trajectory.waypoint_times)
      content.waypoint_times.push_back(last.start + t);
  }
  if (content.trajectory.empty() || content.waypoint_times.size() != content.path.size()) {
    content.path.clear();
    content.waypoint_times.clear();
    if (r.segments.empty()) content.trajectory.clear();
  }
  content.title = std::string("cgrasp run: ") + toString(r.status);
  auto fact = [&](const char* key, double seconds, double scale, const char* unit) {
    std::ostringstream v;
    v << std::fixed << std::setprecision(scale > 1.0 ? 2 : 1) << seconds * scale << unit;
    content.facts.emplace_back(key, v.str());
  };
  content.facts.emplace_back("status", toString(r.status));
  if (!r.reason.empty()) content.facts.emplace_back("reason", r.reason);
  if (!r.target.empty()) content.facts.emplace_back("target", r.target);
  if (r.plan.status == PlanStatus::Exact) {
    content.facts.emplace_back("grasp case", std::to_string(r.plan.grasp_case));
  }
  fact("object detection", r.times.object_detection, 1e3, " ms");
  fact("grasp generation", r.times.grasp_generation, 1e3, " ms");
  fact("path generation", r.times.path_generation, 1e3, " ms");
  fact("execution", r.times.execution, 1.0, " s");
  fact("delay", r.times.delay, 1.0, " s");
  fact("lift", r.times.lift, 1.0, " s");
  if (r.execution.follow.setpoints > 0) {
    fact("max tracking error", r.execution.follow.max_tracking_error, 1e3, " mm");
  }
  if (r.frames_seen > 0) {
    content.facts.emplace_back("frames seen", std::to_string(r.frames_seen));
    for (const ReplanEvent& e : r.replans) {
      std::ostringstream v;
      v << std::fixed << std::setprecision(2) << e.cause
        << (e.planned ? ", planned again" : ", no path");
      std::ostringstream k;
      k << std::fixed << std::setprecision(2) << "halt at " << e.time << " s";
      content.facts.emplace_back(k.str(), v.str());
    }
  }
  return content;
}

void writeRunReport(const std::string& path, const RunRequest& request, const RunResult& result) {
  writeHtmlReportFile(path, runReport(request, result));
}

}  // namespace cgrasp::cli
