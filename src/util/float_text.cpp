// Shortest round-trip float text and strict double parsing (float_text.h).
#include "util/float_text.h"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <version>

namespace phonglab {

#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L

std::optional<double> doubleFromText(std::string_view text) {
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
}

std::string shortestFloatText(float v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

std::string shortestDoubleText(double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

#else

std::optional<double> doubleFromText(std::string_view text) {
    // strtod also takes leading spaces, a '+' and hexadecimal, which from_chars does not.
    if (text.empty() || text.front() == '+' || text.front() == ' ' || text.front() == '\t' ||
        text.find_first_of("xXpP") != std::string_view::npos) {
        return std::nullopt;
    }
    const std::string s(text);
    char* end = nullptr;
    const double value = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size()) return std::nullopt;
    return value;
}

namespace {
template <typename T>
std::string shortest(T v, int maxDigits) {
    char buf[64];
    for (int digits = 1; digits <= maxDigits; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, static_cast<double>(v));
        if (static_cast<T>(std::strtod(buf, nullptr)) == v) break;
    }
    return buf;
}
}  // namespace

std::string shortestFloatText(float v) {
    return shortest(v, 9);
}

std::string shortestDoubleText(double v) {
    return shortest(v, 17);
}

#endif

}  // namespace phonglab
