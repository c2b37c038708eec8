// Shortest round-trip float text and strict double parsing (float_text.h).
#include "util/float_text.h"

#include <algorithm>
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

std::string shortestFloatText(float v) {
    return shortestFloatTextPrinted(v);
}

std::string shortestDoubleText(double v) {
    return shortestDoubleTextPrinted(v);
}

#endif

namespace {
template <typename T>
bool readsBack(const char* text, T v) {
    return static_cast<T>(std::strtod(text, nullptr)) == v;
}

template <typename T>
std::string shortestPrinted(T v, int maxDigits) {
    char buf[64];
    int digits = 1;
    for (; digits < maxDigits; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*e", digits - 1, static_cast<double>(v));
        if (readsBack(buf, v)) break;
    }
    std::snprintf(buf, sizeof buf, "%.*e", digits - 1, static_cast<double>(v));
    const std::string scientific = buf;
    // The same digits written plain: as many decimals as the digits reach below the point.
    const int exponent = std::atoi(scientific.c_str() + scientific.find('e') + 1);
    const int decimals = std::max(0, digits - 1 - exponent);
    std::snprintf(buf, sizeof buf, "%.*f", decimals, static_cast<double>(v));
    const std::string plain = buf;
    return readsBack(plain.c_str(), v) && plain.size() <= scientific.size() ? plain : scientific;
}
}  // namespace

std::string shortestFloatTextPrinted(float v) {
    return shortestPrinted(v, 9);
}

std::string shortestDoubleTextPrinted(double v) {
    return shortestPrinted(v, 17);
}

}  // namespace phonglab
