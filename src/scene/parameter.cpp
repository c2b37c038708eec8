// Parameter values to and from text and JSON, each checked as the float it is stored in.
#include "scene/parameter.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "image/map_source.h"
#include "scene/value_parsing.h"
#include "util/float_text.h"
#include "util/suggest.h"

namespace phonglab {

namespace {

template <class... Ts>
struct Overloaded : Ts... {
    using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

std::string shortestDouble(double v) {
    return shortestDoubleText(v);
}

std::string rangeText(const ParamSpec& p) {
    const std::string range = std::string(p.openLow ? "(" : "[") + shortestDouble(p.lo) + ", " +
                              shortestDouble(p.hi) + "]";
    return p.eitherSign ? range + " or in [-" + shortestDouble(p.hi) + ", -" +
                              shortestDouble(p.lo) + "] (negative mirrors)"
                        : range;
}

std::string rotationText(const ParamSpec& p) {
    return "an angle in [-" + shortestDouble(p.maxDegrees) + ", " + shortestDouble(p.maxDegrees) +
           "] and an axis of non-zero length, each component in " + rangeText(p);
}

// What vector3 and cutoff check, in words: a length of 1e-30 was "not all zero" and refused.
constexpr const char* kNonZeroText = ", not all zero (a length of at least 1e-06)";
constexpr const char* kCutoffOrderText =
    ", inner less than outer and far enough below it that their cosines differ in float (near 0 "
    "degrees at least 0.02 apart), or the two the same: a hard edge";

// One component, checked in float: what the renderer will use.
std::optional<float> component(const ParamSpec& p, double d) {
    if (!std::isfinite(d)) return std::nullopt;
    const float f = static_cast<float>(d);
    const float lo = static_cast<float>(p.lo);
    const float hi = static_cast<float>(p.hi);
    const float size = p.eitherSign ? std::abs(f) : f;
    if (!std::isfinite(f) || size > hi || size < lo || (p.openLow && size <= lo)) {
        return std::nullopt;
    }
    return f;
}

std::optional<glm::vec3> vector3(const ParamSpec& p, const std::vector<double>& v) {
    if (v.size() != 3) return std::nullopt;
    glm::vec3 out;
    for (int i = 0; i < 3; ++i) {
        const auto c = component(p, v[static_cast<std::size_t>(i)]);
        if (!c) return std::nullopt;
        out[i] = *c;
    }
    if (p.nonZero && !(glm::length(out) > 1e-6f)) return std::nullopt;
    return out;
}

// The spot's cone: inner < outer, far enough apart that the cosines differ in float, or the
// soft edge's division would be by zero; or inner == outer, a hard edge (Light casters' 5.3:
// lit where theta > cos(cutoff), the equations' step).
std::optional<glm::vec2> cutoff(const ParamSpec& p, const std::vector<double>& v) {
    if (v.size() != 2) return std::nullopt;
    const auto inner = component(p, v[0]);
    const auto outer = component(p, v[1]);
    if (!inner || !outer || !(*inner <= *outer)) return std::nullopt;
    if (*inner == *outer) return glm::vec2(*inner, *outer);
    if (!(std::cos(glm::radians(*inner)) > std::cos(glm::radians(*outer)))) return std::nullopt;
    return glm::vec2(*inner, *outer);
}

std::optional<Rotation> rotation(const ParamSpec& p, const std::vector<double>& v) {
    if (v.size() != 4 || !std::isfinite(v[0]) || std::abs(v[0]) > p.maxDegrees) return std::nullopt;
    const auto axis = vector3(p, {v[1], v[2], v[3]});
    if (!axis) return std::nullopt;
    return Rotation{static_cast<float>(v[0]), *axis};
}

// How many numbers a value of this type is written with; 0 for the types that are not numbers.
std::size_t numberCount(ValueType t) {
    switch (t) {
        case ValueType::Number:
            return 1;
        case ValueType::Cutoff:
            return 2;
        case ValueType::Vec3:
        case ValueType::Color:
            return 3;
        case ValueType::Rotation:
            return 4;
        default:
            return 0;
    }
}

// An optional point's three numbers (nullopt: they were not three numbers), checked, then stored.
bool storePoint(const ParamSpec& p, std::optional<glm::vec3>* target,
                const std::optional<std::vector<double>>& numbers) {
    const auto point = numbers ? vector3(p, *numbers) : std::nullopt;
    if (!point) return false;
    *target = *point;
    return true;
}

// A material term's strength: checked, stored, and its colour dropped (the strength is used).
bool storeStrength(const ParamSpec& p, const StrengthOrColorRef& r, double d) {
    const auto f = component(p, d);
    if (!f) return false;
    *r.strength = *f;
    r.color->reset();
    return true;
}

// The number types, once read from text or JSON: checked as they are stored, then stored.
bool storeNumbers(const ParamSpec& p, const ValueRef& v, const std::vector<double>& n) {
    switch (p.type) {
        case ValueType::Number: {
            const auto f = component(p, n[0]);
            if (f) *std::get<float*>(v) = *f;
            return f.has_value();
        }
        case ValueType::Vec3:
        case ValueType::Color: {
            const auto x = vector3(p, n);
            if (x) *std::get<glm::vec3*>(v) = *x;
            return x.has_value();
        }
        case ValueType::Cutoff: {
            const auto x = cutoff(p, n);
            if (x) *std::get<glm::vec2*>(v) = *x;
            return x.has_value();
        }
        case ValueType::Rotation: {
            const auto x = rotation(p, n);
            if (x) *std::get<Rotation*>(v) = *x;
            return x.has_value();
        }
        default:
            return false;
    }
}

std::optional<std::vector<double>> jsonNumbers(const nlohmann::json& j, std::size_t count) {
    if (!j.is_array() || j.size() != count) return std::nullopt;
    std::vector<double> out;
    for (const auto& e : j) {
        if (!e.is_number()) return std::nullopt;
        out.push_back(e.get<double>());
    }
    return out;
}

// Stores the choice called `name`; false if there is none.
bool storeChoice(const ParamSpec& p, const ValueRef& v, std::string_view name) {
    for (std::size_t i = 0; i < p.choices.size(); ++i) {
        if (p.choices[i] != name) continue;
        const ChoiceRef& c = std::get<ChoiceRef>(v);
        c.set(c.target, static_cast<int>(i));
        return true;
    }
    return false;
}

// Stores the shape, density and path of a mesh text; its normals, crease and fit are kept.
bool storeMesh(const ValueRef& v, std::string_view text) {
    const auto parsed = parseMeshSpec(text);
    if (!parsed) return false;
    MeshSpec& m = *std::get<MeshSpec*>(v);
    m.shape = parsed->shape;
    m.segments = parsed->segments;
    m.minorSegments = parsed->minorSegments;
    m.path = parsed->path;
    return true;
}

// A map's source, or none ("none": the empty string).
bool storeMapSource(const ValueRef& v, std::string_view text) {
    if (text != "none" && !isMapSource(text)) return false;
    *std::get<std::string*>(v) = text == "none" ? std::string() : std::string(text);
    return true;
}

// Three whole numbers >= lo whose product is at most hi.
bool storeCounts(const ParamSpec& p, const ValueRef& v, double x, double y, double z) {
    double product = 1.0;
    for (const double d : {x, y, z}) {
        if (!std::isfinite(d) || d != std::trunc(d) || d < p.lo || d > p.hi) return false;
        product *= d;
    }
    if (product > p.hi) return false;
    *std::get<glm::ivec3*>(v) =
        glm::ivec3(static_cast<int>(x), static_cast<int>(y), static_cast<int>(z));
    return true;
}

std::string choiceList(const ParamSpec& p) {
    std::string s;
    for (std::size_t i = 0; i < p.choices.size(); ++i) {
        if (i > 0) s += i + 1 == p.choices.size() ? " or " : ", ";
        s += p.choices[i];
    }
    return s;
}

nlohmann::ordered_json number(float f) {
    // Whole numbers are written as integers (32, not 32.0); others by their shortest text.
    if (std::abs(f) < 1e9f && f == std::trunc(f)) return static_cast<long long>(f);
    return std::stod(shortestText(f));
}

}  // namespace

std::string shortestText(float v) {
    return shortestFloatText(v);
}

std::string acceptedText(const ParamSpec& p) {
    switch (p.type) {
        case ValueType::Number:
        case ValueType::OptionalNumber:
            return "a number in " + rangeText(p);
        case ValueType::Vec3:
        case ValueType::Color:
            return std::string(p.shape) + ", each a number in " + rangeText(p) +
                   (p.nonZero ? kNonZeroText : "");
        case ValueType::Cutoff:
            return "INNER,OUTER: degrees in " + rangeText(p) + kCutoffOrderText;
        case ValueType::Size:
            return "WxH with each side a whole number " + shortestDouble(p.lo) + ".." +
                   shortestDouble(p.hi);
        case ValueType::Choice:
            return "one of " + choiceList(p);
        case ValueType::Switch:
            return "on or off";
        case ValueType::Rotation:
            return "DEG,AX,AY,AZ: " + rotationText(p);
        case ValueType::Index:
            return "a whole number >= 0";
        case ValueType::Mesh:
            return std::string(kMeshAccepted);
        case ValueType::Counts:
            return "NX,NY,NZ: whole numbers >= " + shortestDouble(p.lo) +
                   " whose product is at most " + shortestDouble(p.hi);
        case ValueType::OptionalPoint:
            return "camera, or X,Y,Z, each a number in " + rangeText(p);
        case ValueType::OptionalColor:
            return "color (the light's own), or R,G,B, each a number in " + rangeText(p);
        case ValueType::StrengthOrColor:
            return "a strength in " + rangeText(p) + " (times the object colour), or R,G,B, " +
                   "each a number in " + rangeText(p) + " (the term's own colour)";
        case ValueType::MapFile:
            return mapSourceAccepted();
    }
    return {};
}

std::string refusalText(const ParamSpec& p, const std::string& given) {
    if (p.type != ValueType::Choice && p.type != ValueType::Switch) return acceptedText(p);
    std::vector<std::string> names(p.choices.begin(), p.choices.end());
    if (p.type == ValueType::Switch) names = {"on", "off"};
    return acceptedText(p) + didYouMean(given, names);
}

std::string acceptedJson(const ParamSpec& p) {
    switch (p.type) {
        case ValueType::Number:
            return "a number in " + rangeText(p);
        case ValueType::OptionalNumber:
            return "a number in " + rangeText(p) + " or null";
        case ValueType::Vec3:
        case ValueType::Color:
            return "3 numbers in " + rangeText(p) + (p.nonZero ? kNonZeroText : "");
        case ValueType::Cutoff:
            return "2 numbers (inner, outer degrees) in " + rangeText(p) + kCutoffOrderText;
        case ValueType::Size:
            return "2 whole numbers in " + shortestDouble(p.lo) + ".." + shortestDouble(p.hi);
        case ValueType::Choice:
            return "one of " + choiceList(p);
        case ValueType::Switch:
            return "true or false";
        case ValueType::Rotation:
            return "[degrees, x, y, z]: " + rotationText(p);
        case ValueType::Index:
            return "a whole number >= 0";
        case ValueType::Mesh:
            return "a string: " + std::string(kMeshAccepted);
        case ValueType::Counts:
            return "3 whole numbers >= " + shortestDouble(p.lo) + " whose product is at most " +
                   shortestDouble(p.hi);
        case ValueType::OptionalPoint:
            return "null (the camera) or 3 numbers in " + rangeText(p);
        case ValueType::OptionalColor:
            return "null (the light's colour) or 3 numbers in " + rangeText(p);
        case ValueType::StrengthOrColor:
            return "a number in " + rangeText(p) + " (a strength) or 3 numbers in " + rangeText(p) +
                   " (a colour)";
        case ValueType::MapFile:
            return "null (no map) or a string: " + mapSourceAccepted();
    }
    return {};
}

bool setFromText(const ParamSpec& p, const ValueRef& v, std::string_view text) {
    if (const std::size_t count = numberCount(p.type); count > 0) {
        std::optional<std::vector<double>> numbers;
        if (count > 1) {
            numbers = parseFiniteList(text, count);
        } else if (const auto d = parseFinite(text)) {
            numbers = std::vector<double>{*d};
        }
        return numbers && storeNumbers(p, v, *numbers);
    }
    switch (p.type) {
        case ValueType::OptionalNumber: {
            if (text == "none") {  // what toText writes of no value
                std::get<std::optional<double>*>(v)->reset();
                return true;
            }
            const auto d = parseFinite(text);
            if (!d || *d < p.lo || *d > p.hi) return false;
            *std::get<std::optional<double>*>(v) = *d;
            return true;
        }
        case ValueType::Size: {
            const auto s = parseSize(text);
            if (!s || s->width < p.lo || s->height < p.lo || s->width > p.hi || s->height > p.hi) {
                return false;
            }
            *std::get<SizeRef>(v).width = s->width;
            *std::get<SizeRef>(v).height = s->height;
            return true;
        }
        case ValueType::Choice:
            return storeChoice(p, v, text);
        case ValueType::Number:
        case ValueType::Vec3:
        case ValueType::Color:
        case ValueType::Cutoff:
        case ValueType::Rotation:
            break;  // stored above
        case ValueType::Switch:
            if (text != "on" && text != "off") return false;
            *std::get<bool*>(v) = text == "on";
            return true;
        case ValueType::Index: {
            const auto n =
                parseWholeNumber(text, static_cast<long long>(p.lo), static_cast<long long>(p.hi));
            if (!n) return false;
            *std::get<int*>(v) = static_cast<int>(*n);
            return true;
        }
        case ValueType::Mesh:
            return storeMesh(v, text);
        case ValueType::Counts: {
            const auto n = parseFiniteList(text, 3);
            return n && storeCounts(p, v, (*n)[0], (*n)[1], (*n)[2]);
        }
        case ValueType::OptionalPoint:
        case ValueType::OptionalColor: {
            auto* target = std::get<std::optional<glm::vec3>*>(v);
            if (text == (p.type == ValueType::OptionalPoint ? "camera" : "color")) {
                target->reset();
                return true;
            }
            return storePoint(p, target, parseFiniteList(text, 3));
        }
        case ValueType::StrengthOrColor: {
            const StrengthOrColorRef r = std::get<StrengthOrColorRef>(v);
            if (text.find(',') != std::string_view::npos) {
                return storePoint(p, r.color, parseFiniteList(text, 3));
            }
            const auto d = parseFinite(text);
            return d && storeStrength(p, r, *d);
        }
        case ValueType::MapFile:
            return storeMapSource(v, text);
    }
    return false;
}

bool setFromJson(const ParamSpec& p, const ValueRef& v, const nlohmann::json& j) {
    if (const std::size_t count = numberCount(p.type); count > 0) {
        std::optional<std::vector<double>> numbers;
        if (count > 1) {
            numbers = jsonNumbers(j, count);
        } else if (j.is_number()) {
            numbers = std::vector<double>{j.get<double>()};
        }
        return numbers && storeNumbers(p, v, *numbers);
    }
    switch (p.type) {
        case ValueType::OptionalNumber: {
            if (j.is_null()) {
                std::get<std::optional<double>*>(v)->reset();
                return true;
            }
            if (!j.is_number()) return false;
            const double d = j.get<double>();
            if (!std::isfinite(d) || d < p.lo || d > p.hi) return false;
            *std::get<std::optional<double>*>(v) = d;
            return true;
        }
        case ValueType::Size: {
            if (!j.is_array() || j.size() != 2 || !j[0].is_number_integer() ||
                !j[1].is_number_integer()) {
                return false;
            }
            const auto w = j[0].get<long long>(), h = j[1].get<long long>();
            const auto lo = static_cast<long long>(p.lo), hi = static_cast<long long>(p.hi);
            if (w < lo || h < lo || w > hi || h > hi) return false;
            *std::get<SizeRef>(v).width = static_cast<int>(w);
            *std::get<SizeRef>(v).height = static_cast<int>(h);
            return true;
        }
        case ValueType::Choice:
            return j.is_string() && storeChoice(p, v, j.get<std::string>());
        case ValueType::Number:
        case ValueType::Vec3:
        case ValueType::Color:
        case ValueType::Cutoff:
        case ValueType::Rotation:
            break;  // stored above
        case ValueType::Switch:
            if (!j.is_boolean()) return false;
            *std::get<bool*>(v) = j.get<bool>();
            return true;
        case ValueType::Index:
            if (!j.is_number_integer() || j.get<long long>() < static_cast<long long>(p.lo) ||
                j.get<long long>() > static_cast<long long>(p.hi)) {
                return false;
            }
            *std::get<int*>(v) = static_cast<int>(j.get<long long>());
            return true;
        case ValueType::Mesh:
            return j.is_string() && storeMesh(v, j.get<std::string>());
        case ValueType::Counts: {
            if (!j.is_array() || j.size() != 3) return false;
            for (const auto& e : j) {
                if (!e.is_number_integer()) return false;
            }
            return storeCounts(p, v, j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
        }
        case ValueType::OptionalPoint:
        case ValueType::OptionalColor: {
            auto* target = std::get<std::optional<glm::vec3>*>(v);
            if (j.is_null()) {
                target->reset();
                return true;
            }
            return storePoint(p, target, jsonNumbers(j, 3));
        }
        case ValueType::StrengthOrColor: {
            const StrengthOrColorRef r = std::get<StrengthOrColorRef>(v);
            if (j.is_number()) return storeStrength(p, r, j.get<double>());
            return storePoint(p, r.color, jsonNumbers(j, 3));
        }
        case ValueType::MapFile:
            if (j.is_null()) return storeMapSource(v, "none");
            return j.is_string() && storeMapSource(v, j.get<std::string>());
    }
    return false;
}

std::string toText(const ParamSpec& p, const ValueRef& v) {
    auto v3 = [](const glm::vec3& x) {
        return shortestText(x.x) + "," + shortestText(x.y) + "," + shortestText(x.z);
    };
    return std::visit(
        Overloaded{
            [](float* f) { return shortestText(*f); },
            [&](glm::vec3* x) { return v3(*x); },
            [](glm::vec2* x) { return shortestText(x->x) + "," + shortestText(x->y); },
            [](SizeRef s) { return std::to_string(*s.width) + "x" + std::to_string(*s.height); },
            [&](ChoiceRef c) {
                return std::string(p.choices[static_cast<std::size_t>(c.get(c.target))]);
            },
            [](bool* b) { return std::string(*b ? "on" : "off"); },
            [&](Rotation* r) { return shortestText(r->degrees) + "," + v3(r->axis); },
            [](std::optional<double>* t) {
                return t->has_value() ? shortestDouble(**t) : std::string("none");
            },
            [](int* i) { return std::to_string(*i); },
            [](MeshSpec* m) { return meshText(*m); },
            [](glm::ivec3* n) {
                return std::to_string(n->x) + "," + std::to_string(n->y) + "," +
                       std::to_string(n->z);
            },
            [&](std::optional<glm::vec3>* x) {
                if (x->has_value()) return v3(**x);
                return std::string(p.type == ValueType::OptionalPoint ? "camera" : "color");
            },
            [&](StrengthOrColorRef r) {
                return r.color->has_value() ? v3(**r.color) : shortestText(*r.strength);
            },
            [](std::string* m) { return m->empty() ? std::string("none") : *m; },
        },
        v);
}

nlohmann::ordered_json toJson(const ParamSpec& p, const ValueRef& v) {
    using J = nlohmann::ordered_json;
    auto v3 = [](const glm::vec3& x) { return J::array({number(x.x), number(x.y), number(x.z)}); };
    return std::visit(
        Overloaded{
            [](float* f) { return number(*f); },
            [&](glm::vec3* x) { return v3(*x); },
            [](glm::vec2* x) {
                return J::array({number(x->x), number(x->y)});
            },
            [](SizeRef s) {
                return J::array({*s.width, *s.height});
            },
            [&](ChoiceRef c) {
                return J(std::string(p.choices[static_cast<std::size_t>(c.get(c.target))]));
            },
            [](bool* b) { return J(*b); },
            [&](Rotation* r) {
                return J::array(
                    {number(r->degrees), number(r->axis.x), number(r->axis.y), number(r->axis.z)});
            },
            [](std::optional<double>* t) { return t->has_value() ? J(**t) : J(nullptr); },
            [](int* i) { return J(*i); },
            [](MeshSpec* m) { return J(meshText(*m)); },
            [](glm::ivec3* n) {
                return J::array({n->x, n->y, n->z});
            },
            [&](std::optional<glm::vec3>* x) { return x->has_value() ? v3(**x) : J(nullptr); },
            [&](StrengthOrColorRef r) {
                return r.color->has_value() ? v3(**r.color) : number(*r.strength);
            },
            [](std::string* m) { return m->empty() ? J(nullptr) : J(*m); },
        },
        v);
}

bool sameValue(const ValueRef& a, const ValueRef& b) {
    if (a.index() != b.index()) return false;
    return std::visit(
        Overloaded{
            [&](float* x) { return *x == *std::get<float*>(b); },
            [&](glm::vec3* x) { return *x == *std::get<glm::vec3*>(b); },
            [&](glm::vec2* x) { return *x == *std::get<glm::vec2*>(b); },
            [&](SizeRef x) {
                const SizeRef y = std::get<SizeRef>(b);
                return *x.width == *y.width && *x.height == *y.height;
            },
            [&](ChoiceRef x) {
                const ChoiceRef y = std::get<ChoiceRef>(b);
                return x.get(x.target) == y.get(y.target);
            },
            [&](bool* x) { return *x == *std::get<bool*>(b); },
            [&](Rotation* x) { return *x == *std::get<Rotation*>(b); },
            [&](std::optional<double>* x) { return *x == *std::get<std::optional<double>*>(b); },
            [&](int* x) { return *x == *std::get<int*>(b); },
            [&](MeshSpec* x) { return meshText(*x) == meshText(*std::get<MeshSpec*>(b)); },
            [&](glm::ivec3* x) { return *x == *std::get<glm::ivec3*>(b); },
            [&](std::optional<glm::vec3>* x) {
                return *x == *std::get<std::optional<glm::vec3>*>(b);
            },
            // What the term is: a colour of its own, or the strength (a kept strength behind a
            // colour does not change the image).
            [&](StrengthOrColorRef x) {
                const StrengthOrColorRef y = std::get<StrengthOrColorRef>(b);
                if (x.color->has_value() || y.color->has_value()) return *x.color == *y.color;
                return *x.strength == *y.strength;
            },
            [&](std::string* x) { return *x == *std::get<std::string*>(b); },
        },
        a);
}

std::vector<std::string> refusedTexts(const ParamSpec& p) {
    const std::string below = shortestDouble(p.lo - std::max(1.0, std::abs(p.lo)));
    const std::string above = shortestDouble(p.hi + std::max(1.0, std::abs(p.hi)));
    const std::string lo = shortestDouble(p.lo);
    const std::string mid = shortestDouble((p.lo + p.hi) / 2);
    switch (p.type) {
        case ValueType::Number:
        case ValueType::OptionalNumber: {
            std::vector<std::string> out = {below, above, "nan", "inf", "1,2", "", "x" + mid};
            if (p.openLow) out.push_back(lo);
            if (p.type == ValueType::Number && p.openLow && p.lo == 0.0) out.push_back("1e-50");
            return out;
        }
        case ValueType::Vec3:
        case ValueType::Color: {
            if (p.eitherSign) {
                // Sizes below lo and above hi, of either sign; zero.
                const std::string small = shortestDouble(p.lo / 2);
                return {small + "," + mid + "," + mid,
                        "-" + small + "," + mid + "," + mid,
                        mid + "," + above + "," + mid,
                        mid + ",-" + above + "," + mid,
                        mid + ",0," + mid,
                        mid + "," + mid,
                        mid + ",nan," + mid};
            }
            std::vector<std::string> out = {below + "," + mid + "," + mid,
                                            mid + "," + above + "," + mid,
                                            mid + "," + mid,
                                            mid + "," + mid + "," + mid + "," + mid,
                                            mid + ",nan," + mid,
                                            mid + ",," + mid};
            if (p.nonZero) out.push_back("0,0,0");
            return out;
        }
        case ValueType::Cutoff:
            return {"20,10", "10,10", below + ",10", "10," + above, "10", "0,1e-9"};
        case ValueType::Size:
            return {"0x600", "800x" + above, "800", "80.5x60", "-4x4", "x"};
        case ValueType::Choice:
            return {std::string(p.choices[0]) + "x", "", "NONE"};
        case ValueType::Switch:
            return {"yes", "true", "ON", ""};
        case ValueType::Rotation:
            return {"45,0,0,0",
                    "45,0,1",
                    shortestDouble(p.maxDegrees * 2) + ",0,1,0",
                    "30,1e30,1e30,0",
                    "30," + above + ",1,0",
                    "30,nan,1,0"};
        case ValueType::Index:
            return {shortestDouble(p.lo - 1), shortestDouble(p.hi + 1), "1.5", "x"};
        case ValueType::Mesh:
            return {"cubes",       "",        "cube:0",    "cube:1025", "sphere:2",
                    "sphere:2049", "torus:8", "torus:8,2", "plane:0",   "plane:x",
                    "cube:-1",     ".obj",    "sphere:16x"};
        case ValueType::OptionalPoint:
            return {"cam", "", mid + "," + mid, mid + "," + above + "," + mid, mid + ",nan," + mid,
                    "none"};
        case ValueType::OptionalColor:
            return {
                "colour", "", mid + "," + mid, mid + "," + above + "," + mid, mid + ",nan," + mid,
                "-1,0,0"};
        case ValueType::StrengthOrColor:
            return {below,
                    above,
                    "nan",
                    "",
                    "x",
                    mid + "," + mid,
                    mid + "," + mid + "," + mid + "," + mid,
                    mid + "," + above + "," + mid,
                    mid + ",nan," + mid,
                    "-1,0,0",
                    "color"};
        case ValueType::MapFile:
            return {"", "builtin:", "builtin:crates", "builtin:CRATE", "builtin:crate:1"};
        case ValueType::Counts: {
            const std::string hi = shortestDouble(p.hi);
            return {"0,1,1",     "1,-1,1",       "1.5,1,1", "2,2",    "1,1,1,1",
                    hi + ",2,1", "1,1," + above, "x,1,1",   "1,nan,1"};
        }
    }
    return {};
}

}  // namespace phonglab
