// The analysis's rows and its first wrong line as JSON (explain's, the page's table).
#include "exercise/line_json.h"

namespace phonglab {

nlohmann::ordered_json lineAnalysisJson(const LineAnalysis& a) {
    using Json = nlohmann::ordered_json;
    Json variables = Json::array();
    for (const VariableRow& v : a.variables) {
        Json corners = Json::array();
        for (std::size_t k = 0; k < v.cornersYours.size(); ++k) {
            corners.push_back(
                {{"yours", v.cornersYours[k]},
                 {"expected",
                  k < v.cornersExpected.size() ? Json(v.cornersExpected[k]) : Json::array()}});
        }
        variables.push_back(
            {{"stage", v.stage},
             {"file", v.file},
             {"line", v.line},
             {"code", v.code},
             {"variable", v.variable},
             {"type", v.type},
             {"function", v.function},
             {"occurrence", v.occurrence + 1},
             {"yours", v.yours},
             {"expected", v.expected},
             {"quantity", v.quantity.empty() ? Json(nullptr) : Json(v.quantity)},
             {"relation", v.relation},
             {"status", statusName(v.status)},
             {"first_wrong", v.first},
             {"part", v.part},
             {"follows_from", v.followsFrom > 0 ? Json(v.followsFrom) : Json(nullptr)},
             {"corners", corners}});
    }
    Json j = Json::object();
    j["variables"] = variables;
    j["first_wrong_line"] =
        a.first ? Json{{"file", a.first->file},        {"line", a.first->line},
                       {"code", a.first->code},        {"variable", a.first->variable},
                       {"yours", a.first->yours},      {"expected", a.first->expected},
                       {"relation", a.first->relation}}
                : Json(nullptr);
    j["images_pass"] = a.imagesPass;
    j["matched_over"] = a.points;
    if (!a.unavailable.empty()) j["variables_unavailable"] = a.unavailable;
    if (!a.cornersMissing.empty()) j["corners_missing"] = a.cornersMissing;
    if (!a.truncated.empty()) j["trace_truncated"] = a.truncated;
    return j;
}

}  // namespace phonglab
