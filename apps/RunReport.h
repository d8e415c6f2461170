// The page of a whole operation (`cgrasp run --report`, `cgrasp demo`): what was detected,
// the planning scene, the grasp, and everything the arm was driven along, every segment
// of a replanned run on one clock, with the measured states where they were recorded.
#pragma once

#include <string>

#include "HtmlReport.h"
#include "cgrasp/pipeline/GraspPipeline.h"

namespace cgrasp::cli {

/// The page's content for `result` of `request`.
ReportContent runReport(const RunRequest& request, const RunResult& result);

/// Writes runReport(...) to `path`; throws InputError naming the path when it cannot.
void writeRunReport(const std::string& path, const RunRequest& request, const RunResult& result);

}  // namespace cgrasp::cli
