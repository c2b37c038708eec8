// The line analysis's findings in words.
#include "exercise/line_finding.h"

#include <algorithm>

#include <cstdio>

namespace phonglab {

std::string numberText(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", static_cast<double>(v));
    std::string s = buf;
    if (s == "-0") s = "0";
    return s;
}

std::string valueText(const std::vector<float>& v) {
    if (v.size() == 1) return numberText(v[0]);
    std::string s = "(";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + numberText(v[i]);
    return s + ")";
}

std::string lineFindingText(const LineFinding& f) {
    std::string s = "line " + std::to_string(f.line) + " of " + f.file + ": `" + f.code + "`";
    if (!f.variable.empty()) {
        s += ": " + f.variable + " is " + valueText(f.yours) + " at this pixel";
        if (!f.expected.empty() && !f.quantity.empty()) {
            // "where L, the unit vector to the light, is": a quantity's words in commas.
            const bool aside = f.quantity.find(", ") != std::string::npos;
            s += ", where " + f.quantity + (aside ? ", is " : " is ") + valueText(f.expected);
        }
    }
    if (!f.relation.empty()) s += ": yours is " + f.relation;
    return s;
}

const char* statusName(VariableStatus s) {
    switch (s) {
        case VariableStatus::Right:
            return "right";
        case VariableStatus::Wrong:
            return "wrong";
        case VariableStatus::Unmatched:
            return "unmatched";
        case VariableStatus::Constant:
            return "constant";
        case VariableStatus::Logic:
            return "logic";
    }
    return "unmatched";
}

std::string cornersText(const VariableRow& r) {
    if (r.cornersYours.empty()) return {};
    auto list = [](const std::vector<std::vector<float>>& values) {
        std::string s;
        for (std::size_t k = 0; k < values.size(); ++k) {
            if (k > 0) s += ", ";
            s += values[k].empty() ? std::string("not reached") : valueText(values[k]);
        }
        return s;
    };
    std::string out = "at the corners " + list(r.cornersYours);
    const bool anyExpected = std::any_of(r.cornersExpected.begin(), r.cornersExpected.end(),
                                         [](const std::vector<float>& e) { return !e.empty(); });
    if (anyExpected && !statusFine(r.status)) out += "; expected " + list(r.cornersExpected);
    return out;
}

std::string variablesTable(const std::vector<VariableRow>& rows) {
    std::string out;
    for (const VariableRow& r : rows) {
        std::string name = r.part ? "  " + r.variable : r.variable;
        if (r.occurrence > 0) name += " #" + std::to_string(r.occurrence + 1);
        char head[160];
        std::snprintf(head, sizeof head, "  %-8s %4d  %-22s %-26s", r.stage.c_str(), r.line,
                      name.c_str(), valueText(r.yours).c_str());
        out += head;
        if (!r.expected.empty() && !statusFine(r.status)) {
            out += " expected " + valueText(r.expected) + ";";
        }
        out += " " + r.relation;
        if (r.first) out += "   <- the first wrong line";
        if (r.followsFrom > 0)
            out += "   (follows from line " + std::to_string(r.followsFrom) + ")";
        out += "\n";
        if (const std::string corners = cornersText(r); !corners.empty())
            out += std::string(47, ' ') + corners + "\n";
    }
    return out;
}

}  // namespace phonglab
