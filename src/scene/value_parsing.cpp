// Number parsing: locale-independent and strict (util/float_text.h, std::from_chars).
#include "scene/value_parsing.h"

#include <charconv>
#include <cmath>

#include "util/float_text.h"

namespace phonglab {

std::optional<double> parseFinite(std::string_view text) {
    // from_chars rejects a leading '+', which people do type; accept it once.
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    if (text.empty()) return std::nullopt;
    const std::optional<double> value = doubleFromText(text);
    if (!value || !std::isfinite(*value)) return std::nullopt;
    return value;
}

std::optional<std::vector<double>> parseFiniteList(std::string_view text, std::size_t count) {
    std::vector<double> values;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        const auto part =
            text.substr(start, comma == std::string_view::npos ? text.npos : comma - start);
        const auto v = parseFinite(part);
        if (!v) return std::nullopt;
        values.push_back(*v);
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    if (values.size() != count) return std::nullopt;
    return values;
}

std::optional<long> parseWholeNumber(std::string_view text, long lo, long hi) {
    long v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size() || v < lo || v > hi) {
        return std::nullopt;
    }
    return v;
}

std::optional<Size2> parseSize(std::string_view text) {
    const std::size_t x = text.find('x');
    if (x == std::string_view::npos) return std::nullopt;
    auto whole = [](std::string_view s) -> std::optional<int> {
        int v = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
        return v;
    };
    const auto w = whole(text.substr(0, x));
    const auto h = whole(text.substr(x + 1));
    if (!w || !h) return std::nullopt;
    return Size2{*w, *h};
}

}  // namespace phonglab
