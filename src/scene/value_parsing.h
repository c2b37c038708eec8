// Strict parsing of command-line numbers, vectors and sizes (no trailing junk, no nan or inf).
#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace phonglab {

// A finite number, the whole text; nullopt otherwise.
std::optional<double> parseFinite(std::string_view text);

// Exactly `count` finite numbers separated by commas; nullopt otherwise.
std::optional<std::vector<double>> parseFiniteList(std::string_view text, std::size_t count);

// A whole number in [lo, hi], the whole text; nullopt otherwise.
std::optional<long> parseWholeNumber(std::string_view text, long lo, long hi);

struct Size2 {
    int width;
    int height;
};
// "WxH" with whole numbers; nullopt otherwise (ranges are the caller's to check).
std::optional<Size2> parseSize(std::string_view text);

}  // namespace phonglab
