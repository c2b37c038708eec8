// A check's report as JSON: what `phonglab check --json` prints and the web page's check
// returns, one shape for both.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "exercise/grade.h"

namespace phonglab {

// {"exercise", "passed", "found": {...}, "scenes": [{"name", "passed", "max", "mean",
// "command"}], "diagnosis": null | {"mistake", "terms", "pixel", "message"}, "hints",
// "missing_terms"}; `commands` gives each scene's render line (null where there is none).
nlohmann::ordered_json checkReportJson(const CheckReport& r,
                                       const std::vector<std::optional<std::string>>& commands);

}  // namespace phonglab
