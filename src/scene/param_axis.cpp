// Parsing --param lists, ranges and ramps against the scene flags' own checks.
#include "scene/param_axis.h"

#include <cmath>
#include <sstream>

#include "scene/parameter.h"
#include "scene/usage_error.h"
#include "scene/value_parsing.h"

namespace phonglab {

namespace {
const SceneFlagInfo* valueFlagNamed(const std::string& name) {
    const std::string flag = name.rfind("--", 0) == 0 ? name : "--" + name;
    for (const SceneFlagInfo& f : sceneFlags()) {
        if (f.flag == flag && !f.shape.empty()) return &f;
    }
    return nullptr;
}

std::string flagNames() {
    std::string out;
    for (const SceneFlagInfo& f : sceneFlags()) {
        if (f.shape.empty()) continue;
        if (!out.empty()) out += ", ";
        out += f.flag.substr(2);
    }
    return out;
}

// NAME and the text after '=', with the flag looked up; throws naming --param.
std::pair<const SceneFlagInfo*, std::string> split(const std::string& text,
                                                   const std::string& shape) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
        throw UsageError("--param", text, shape);
    }
    const std::string name = text.substr(0, eq);
    const SceneFlagInfo* f = valueFlagNamed(name);
    if (f == nullptr) {
        throw UsageError("--param", text,
                         "NAME=... where NAME is a scene flag without its dashes: " + flagNames());
    }
    return {f, text.substr(eq + 1)};
}

// The parts between separators, each without the spaces around it ("2, 4" is "2" and "4").
std::vector<std::string> splitOn(const std::string& text, char sep) {
    auto trimmed = [](std::string part) {
        const auto first = part.find_first_not_of(' ');
        if (first == std::string::npos) return std::string();
        return part.substr(first, part.find_last_not_of(' ') - first + 1);
    };
    std::vector<std::string> out;
    std::string part;
    std::istringstream in(text);
    while (std::getline(in, part, sep)) out.push_back(trimmed(part));
    if (!text.empty() && text.back() == sep) out.emplace_back();
    return out;
}

std::string numberText(double v) {
    return shortestText(static_cast<float>(v));
}
}  // namespace

Scene withParam(const Scene& base, const std::string& flag, const std::string& value) {
    try {
        return applyFlags(base, {{flag, {value}}});
    } catch (const UsageError& e) {
        throw UsageError("--param " + flag.substr(2) + "=" + value + ": " + e.what());
    }
}

ParamAxis parseParamAxis(const std::string& text, const Scene& base) {
    const auto [info, rest] =
        split(text, "NAME=V1,V2,... or NAME=A:B:STEP (NAME a scene flag without its dashes)");
    ParamAxis axis{info->flag.substr(2), info->flag, {}};
    // A material term is a strength or a colour: its strengths are listed with ',' as numbers
    // are, its colours (or a mix) with ';' as vectors are.
    const bool term = info->spec != nullptr && info->spec->type == ValueType::StrengthOrColor;
    const bool ownCommas =
        term ? rest.find(';') != std::string::npos
             : info->shape.find(',') != std::string::npos || info->flag == "--light";
    const bool numeric = info->spec != nullptr && (info->spec->type == ValueType::Number || term);
    const auto range = splitOn(rest, ':');
    const bool choice = info->spec != nullptr && info->spec->type == ValueType::Choice;
    if (choice && rest == "all") {
        // Every choice in its order: the table's 24 materials, every mistake, every view.
        for (const std::string_view c : info->spec->choices) axis.values.emplace_back(c);
    } else if (numeric && range.size() == 3) {
        const auto a = parseFinite(range[0]), b = parseFinite(range[1]),
                   step = parseFinite(range[2]);
        if (!a || !b || !step || *step <= 0.0 || *b < *a) {
            throw UsageError("--param", text, "A:B:STEP with numbers A <= B and STEP > 0");
        }
        // The values are A + i STEP (not summed, so no drift), up to B with a little slack for
        // a STEP that does not divide B - A exactly in binary.
        const double count = std::floor((*b - *a) / *step + 1e-9) + 1.0;
        if (count > static_cast<double>(kMaxAxisValues)) {
            throw UsageError("--param", text,
                             "at most " + std::to_string(kMaxAxisValues) + " values on one axis");
        }
        for (int i = 0; i < static_cast<int>(count); ++i) {
            axis.values.push_back(numberText(*a + *step * i));
        }
    } else {
        axis.values =
            splitOn(rest, ownCommas ? ';' : (rest.find(';') != std::string::npos ? ';' : ','));
    }
    if (axis.values.size() > kMaxAxisValues) {
        throw UsageError("--param", text,
                         "at most " + std::to_string(kMaxAxisValues) + " values on one axis");
    }
    for (const std::string& v : axis.values) {
        if (v.empty()) {
            throw UsageError("--param", text,
                             std::string("values separated by ") + (ownCommas ? "';'" : "','") +
                                 ", none of them empty");
        }
        (void)withParam(base, axis.flag, v);
    }
    return axis;
}

ParamRamp parseParamRamp(const std::string& text, const Scene& base) {
    const auto [info, rest] = split(text, "NAME=A:B (NAME a scene flag without its dashes)");
    const ParamSpec* spec = info->spec;
    const bool rampable =
        spec != nullptr &&
        (spec->type == ValueType::Number || spec->type == ValueType::Vec3 ||
         spec->type == ValueType::Color || spec->type == ValueType::StrengthOrColor);
    if (!rampable) {
        throw UsageError("--param", text,
                         "a flag that takes a number or X,Y,Z / R,G,B (" + info->flag + " takes " +
                             info->shape + ", which cannot be interpolated)");
    }
    const auto ends = splitOn(rest, ':');
    // A material term ramps between two strengths or two colours, as its ends are written.
    const bool oneNumber = spec->type == ValueType::Number ||
                           (spec->type == ValueType::StrengthOrColor && !ends.empty() &&
                            ends[0].find(',') == std::string::npos);
    const std::size_t n = oneNumber ? 1 : 3;
    const std::string shape = n == 1 ? "A:B with numbers" : "X,Y,Z:X,Y,Z";
    if (ends.size() != 2) throw UsageError("--param", text, shape);
    const auto from = parseFiniteList(ends[0], n), to = parseFiniteList(ends[1], n);
    if (!from || !to) throw UsageError("--param", text, shape);
    (void)withParam(base, info->flag, ends[0]);
    (void)withParam(base, info->flag, ends[1]);
    return {info->flag.substr(2), info->flag, *from, *to};
}

std::string ParamRamp::textAt(double t) const {
    std::string out;
    for (std::size_t i = 0; i < from.size(); ++i) {
        // The ends are exactly the values given, not a rounding of them.
        const double v = t <= 0.0 ? from[i] : t >= 1.0 ? to[i] : from[i] + (to[i] - from[i]) * t;
        if (i > 0) out += ',';
        out += numberText(v);
    }
    return out;
}

}  // namespace phonglab
