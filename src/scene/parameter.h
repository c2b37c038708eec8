// Parameter: one scene value's description (name, type, range, help, panel widget) and a
// reference to where it is stored. Text, JSON, validation and the panel all go through these.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "scene/scene.h"

namespace phonglab {

enum class ValueType {
    Number,           // float
    Vec3,             // three floats
    Color,            // three floats, shown as a colour
    Cutoff,           // a spot's inner and outer angle, inner < outer (or equal: a hard edge)
    Size,             // WxH whole numbers
    Choice,           // one name of a list
    Switch,           // on|off, true|false
    Rotation,         // degrees and an axis
    OptionalNumber,   // a double, or none (JSON null)
    Index,            // a whole number >= 0 (checked against its list by the scene)
    Mesh,             // a shape with its density, or an OBJ file (geometry/mesh_spec.h)
    Counts,           // three whole numbers >= lo whose product is at most hi (a grid)
    OptionalPoint,    // three floats, or the camera's position (text "camera", JSON null)
    OptionalColor,    // three floats, or the light's one colour (text "color", JSON null)
    StrengthOrColor,  // a float (times the object colour), or three (a colour of its own)
    MapFile,          // a lighting map: none, builtin:NAME or a PNG or JPEG file's path
};

// Where a choice lives: an enum of any type, read and written as its index in the names.
struct ChoiceRef {
    void* target;
    int (*get)(const void*);
    void (*set)(void*, int);
};
template <typename E>
ChoiceRef choiceRef(E& e) {
    return {&e, [](const void* p) { return static_cast<int>(*static_cast<const E*>(p)); },
            [](void* p, int v) { *static_cast<E*>(p) = static_cast<E>(v); }};
}
struct SizeRef {
    int* width;
    int* height;
};
// A material term: its strength, and its colour when it has one of its own (which then wins).
struct StrengthOrColorRef {
    float* strength;
    std::optional<glm::vec3>* color;
};

using ValueRef = std::variant<float*, glm::vec3*, glm::vec2*, SizeRef, ChoiceRef, bool*, Rotation*,
                              std::optional<double>*, int*, MeshSpec*, glm::ivec3*,
                              std::optional<glm::vec3>*, StrengthOrColorRef, std::string*>;

// How the lab's panel shows a parameter.
enum class Widget { None, Slider, LogSlider, Drag, Color, Radio, Combo, Checkbox };

struct ParamSpec {
    std::string_view key;   // the JSON key; also the key in `--light kind:key=value`
    std::string_view flag;  // the command-line flag, or empty
    ValueType type = ValueType::Number;
    double lo = 0.0;  // every component's range
    double hi = 0.0;
    bool openLow = false;     // lo itself excluded
    bool nonZero = false;     // a vector must have a length (an axis, a direction)
    bool eitherSign = false;  // [lo, hi] bounds each component's size; its sign is free (scale)
    double maxDegrees =
        0.0;  // a rotation's angle, in [-maxDegrees, maxDegrees]; lo, hi bound its axis
    std::span<const std::string_view> choices;
    std::string_view help;
    Widget widget = Widget::None;
    float panelLo = 0.0f;  // a slider's range, inside [lo, hi]
    float panelHi = 0.0f;
    std::string_view shape;  // how a value is written on the command line ("X,Y,Z")
};

// What is accepted, for messages: "a number in [0, 10]", "X,Y,Z, each a number in [...]".
std::string acceptedText(const ParamSpec& p);
// What is accepted, and for a name that is a typo of a choice the nearest one ("one of phong,
// gouraud ... (did you mean gouraud?)"): a refused value's message.
std::string refusalText(const ParamSpec& p, const std::string& given);
// The JSON form's description: "3 numbers in [0, 10]", "a number in (0, 4096]".
std::string acceptedJson(const ParamSpec& p);

// Parses command-line text into the value; false (and nothing stored) if it is not accepted.
// Numbers are checked as the floats they are stored in, so a value that rounds out of range
// (or to an excluded end) is refused rather than stored.
bool setFromText(const ParamSpec& p, const ValueRef& v, std::string_view text);
// The same from JSON.
bool setFromJson(const ParamSpec& p, const ValueRef& v, const nlohmann::json& j);
// The value as command-line text that parses back to exactly the same value.
std::string toText(const ParamSpec& p, const ValueRef& v);
// The value as JSON that reads back to exactly the same value.
nlohmann::ordered_json toJson(const ParamSpec& p, const ValueRef& v);
bool sameValue(const ValueRef& a, const ValueRef& b);

// Command-line texts this parameter must refuse, made from its type and range: the bad-value
// tests are generated from these.
std::vector<std::string> refusedTexts(const ParamSpec& p);

// A float as the shortest text that reads back to the same float ("0.31", not 0.310000002).
std::string shortestText(float v);

}  // namespace phonglab
