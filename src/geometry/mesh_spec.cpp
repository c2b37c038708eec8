// Mesh spec text: shape names with densities, or an OBJ path.
#include "geometry/mesh_spec.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <stdexcept>

namespace phonglab {

namespace {
bool endsWithObj(std::string_view text) {
    if (text.size() < 5) return false;  // at least one character before ".obj"
    std::string tail(text.substr(text.size() - 4));
    std::transform(tail.begin(), tail.end(), tail.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return tail == ".obj";
}

// A whole number in [lo, hi] and nothing else (no sign, no spaces).
std::optional<long> parseWholeNumber(std::string_view text, long lo, long hi) {
    if (text.empty() || !std::isdigit(static_cast<unsigned char>(text[0]))) return std::nullopt;
    long n = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), n);
    if (r.ec != std::errc{} || r.ptr != text.data() + text.size() || n < lo || n > hi) {
        return std::nullopt;
    }
    return n;
}
}  // namespace

std::optional<MeshSpec> parseMeshSpec(std::string_view text) {
    MeshSpec s;
    // A file name ends at a NUL for the system: "a\0b.obj" would open "a".
    if (text.find('\0') != std::string_view::npos) return std::nullopt;
    if (endsWithObj(text)) {
        s.shape = MeshShape::File;
        s.path = std::string(text);
        return s;
    }
    const std::size_t colon = text.find(':');
    const std::string_view name = text.substr(0, colon);
    const bool dense = colon != std::string_view::npos;
    const std::string_view args = dense ? text.substr(colon + 1) : std::string_view{};
    auto count = [&](long lo, long hi) -> std::optional<int> {
        const auto n = parseWholeNumber(args, lo, hi);
        if (!n) return std::nullopt;
        return static_cast<int>(*n);
    };
    if (name == "cube") {
        s.shape = MeshShape::Cube;
        if (!dense) return s;
        const auto n = count(1, kMaxCubeDivisions);
        if (!n) return std::nullopt;
        s.segments = *n;
        return s;
    }
    if (name == "sphere" || name == "plane") {
        s.shape = name == "sphere" ? MeshShape::Sphere : MeshShape::Plane;
        if (!dense) return s;
        const auto n = count(s.shape == MeshShape::Sphere ? 3 : 1, kMaxShapeSegments);
        if (!n) return std::nullopt;
        s.segments = *n;
        return s;
    }
    if (name == "torus") {
        s.shape = MeshShape::Torus;
        if (!dense) return s;
        const std::size_t comma = args.find(',');
        if (comma == std::string_view::npos) return std::nullopt;
        const auto m = parseWholeNumber(args.substr(0, comma), 3, kMaxShapeSegments);
        const auto n = parseWholeNumber(args.substr(comma + 1), 3, kMaxShapeSegments);
        if (!m || !n) return std::nullopt;
        s.segments = static_cast<int>(*m);
        s.minorSegments = static_cast<int>(*n);
        return s;
    }
    return std::nullopt;
}

MeshSpec meshSpecOf(std::string_view text) {
    const auto s = parseMeshSpec(text);
    if (!s) throw std::invalid_argument("not a mesh: " + std::string(text));
    return *s;
}

std::string meshText(const MeshSpec& s) {
    switch (s.shape) {
        case MeshShape::File:
            return s.path;
        case MeshShape::Cube:
            return s.segments == 0 ? "cube" : "cube:" + std::to_string(s.segments);
        case MeshShape::Sphere:
            return s.segments == 0 ? "sphere" : "sphere:" + std::to_string(s.segments);
        case MeshShape::Plane:
            return s.segments == 0 ? "plane" : "plane:" + std::to_string(s.segments);
        case MeshShape::Torus:
            return s.segments == 0 ? "torus"
                                   : "torus:" + std::to_string(s.segments) + "," +
                                         std::to_string(s.minorSegments);
    }
    return {};
}

}  // namespace phonglab
