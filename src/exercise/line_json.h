// The line-by-line analysis as JSON: what `phonglab explain --json` adds for the learner's
// program and what the page's table reads, one shape for both.
#pragma once

#include <nlohmann/json.hpp>

#include "exercise/line_finding.h"

namespace phonglab {

// {"variables": [{"stage", "file", "line", "code", "variable", "type", "function",
// "occurrence", "yours", "expected", "quantity", "relation", "status", "first_wrong", "part",
// "follows_from", "corners": [{"yours", "expected"}]}], "first_wrong_line": null | {"file",
// "line", "code", "variable", "yours", "expected", "relation"}, "images_pass", "matched_over"},
// with "variables_unavailable", "corners_missing" and "trace_truncated" where there is a
// reason to give.
nlohmann::ordered_json lineAnalysisJson(const LineAnalysis& a);

}  // namespace phonglab
