// The report's fields under the keys the issue and docs give them.
#include "exercise/report_json.h"

#include "exercise/report_text.h"

namespace phonglab {

namespace {
// A line's built-ins' values: [{"code", "yours", "expected", "relation"}].
nlohmann::ordered_json partsJson(const std::vector<VariableRow>& parts) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const VariableRow& p : parts) {
        out.push_back({{"code", p.variable},
                       {"yours", p.yours},
                       {"expected", p.expected},
                       {"relation", p.relation}});
    }
    return out;
}

const char* termText(TermVerdict t) {
    return t == TermVerdict::Ok ? "ok" : "wrong";
}
}  // namespace

nlohmann::ordered_json checkReportJson(const CheckReport& r,
                                       const std::vector<std::optional<std::string>>& commands) {
    using Json = nlohmann::ordered_json;
    Json j;
    j["exercise"] = std::string(r.exercise->name);
    j["passed"] = r.passed;
    j["found"] = {{"ambient", r.found.ambient},
                  {"diffuse", r.found.diffuse},
                  {"specular", r.found.specular},
                  {"shininess", r.found.shininess},
                  {"specular_guard", r.found.specularGuard}};
    j["scenes"] = Json::array();
    for (std::size_t i = 0; i < r.scenes.size(); ++i) {
        const SceneVerdict& v = r.scenes[i];
        const std::optional<std::string> command = i < commands.size() ? commands[i] : std::nullopt;
        j["scenes"].push_back({{"name", v.name},
                               {"passed", v.passed},
                               {"within_thresholds", v.matched},
                               {"missing", v.missing.empty() ? Json(nullptr) : Json(v.missing)},
                               {"max", v.max},
                               {"mean", v.mean},
                               {"command", command ? Json(*command) : Json(nullptr)}});
    }
    if (r.diagnosis) {
        const Diagnosis& d = *r.diagnosis;
        // The name the message gives, a classic mistake's or a chapter's slip's.
        const Json named =
            d.mistake ? Json(std::string(kMistakes[static_cast<std::size_t>(*d.mistake)].name))
            : !d.slip.empty() ? Json(d.slip)
                              : Json(nullptr);
        Json terms = {{"ambient", termText(d.ambient)},
                      {"diffuse", termText(d.diffuse)},
                      {"specular", termText(d.specular)}};
        if (d.emission) terms["emission"] = termText(*d.emission);
        j["diagnosis"] = {
            {"mistake", named},
            {"mistake_kind", d.mistake         ? Json("mistake")
                             : !d.slip.empty() ? Json("slip")
                                               : Json(nullptr)},
            {"terms", terms},
            {"pixel",
             {{"scene", d.pixelScene},
              {"x", d.x},
              {"y", d.y},
              {"yours", {d.yours.r, d.yours.g, d.yours.b}},
              {"expected", {d.expected.r, d.expected.g, d.expected.b}}}},
            {"ledger", d.ledger},
            {"message", d.message},
            {"line", d.line ? Json{{"file", d.line->file},
                                   {"line", d.line->line},
                                   {"code", d.line->code},
                                   {"variable", d.line->variable.empty() ? Json(nullptr)
                                                                         : Json(d.line->variable)},
                                   {"yours", d.line->yours},
                                   {"expected", d.line->expected},
                                   {"relation", d.line->relation},
                                   {"parts", partsJson(d.line->parts)}}
                            : Json(nullptr)}};
    } else {
        j["diagnosis"] = nullptr;
    }
    j["hints"] = r.hints;
    j["warnings"] = r.warnings;
    j["missing_terms"] = r.missingTerms;
    // The lines as the command line prints them, so that no front end words them again.
    j["verdict"] = verdictText(r);
    j["constants"] = constantsText(r.exercise, r.found);
    j["pixel"] = r.diagnosis ? pixelText(*r.diagnosis) : "";
    return j;
}

}  // namespace phonglab
