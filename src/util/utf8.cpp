// UTF-8 validation by the table of well-formed byte sequences (Unicode 15, table 3-7).
#include "util/utf8.h"

#include <cstddef>
#include <cstdio>

namespace phonglab {

namespace {
// The length of the well-formed sequence at s[i], or 0 when the bytes there are not one.
std::size_t sequenceAt(std::string_view s, std::size_t i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char b0 = byte(i);
    if (b0 < 0x80) return 1;
    std::size_t n = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // the range of the second byte
    if (b0 >= 0xC2 && b0 <= 0xDF) {
        n = 2;
    } else if (b0 >= 0xE0 && b0 <= 0xEF) {
        n = 3;
        if (b0 == 0xE0) lo = 0xA0;  // no overlong forms
        if (b0 == 0xED) hi = 0x9F;  // no surrogates
    } else if (b0 >= 0xF0 && b0 <= 0xF4) {
        n = 4;
        if (b0 == 0xF0) lo = 0x90;
        if (b0 == 0xF4) hi = 0x8F;  // nothing past U+10FFFF
    } else {
        return 0;
    }
    if (i + n > s.size()) return 0;
    if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
    for (std::size_t k = 2; k < n; ++k) {
        if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
    }
    return n;
}
}  // namespace

bool isUtf8(std::string_view s) {
    for (std::size_t i = 0; i < s.size();) {
        const std::size_t n = sequenceAt(s, i);
        if (n == 0) return false;
        i += n;
    }
    return true;
}

namespace {
// `s` with its stray bytes (and, with `controls`, its control characters) as \xNN, up to about
// `limit` bytes of output; `rest` is where it stopped.
std::string escaped(std::string_view s, bool controls, std::size_t limit, std::size_t& rest) {
    std::string out;
    std::size_t i = 0;
    while (i < s.size() && out.size() < limit) {
        const std::size_t n = sequenceAt(s, i);
        const auto b = static_cast<unsigned char>(s[i]);
        if (n == 0 || (controls && (b < 0x20 || b == 0x7F))) {
            char hex[5];
            std::snprintf(hex, sizeof hex, "\\x%02X", b);
            out += hex;
            ++i;
        } else {
            out.append(s.substr(i, n));
            i += n;
        }
    }
    rest = i;
    return out;
}
}  // namespace

std::string escapeNonUtf8(std::string_view s) {
    std::size_t rest = 0;
    return escaped(s, false, std::string::npos, rest);
}

std::string valueForMessage(std::string_view s, std::size_t limit) {
    std::size_t rest = 0;
    std::string out = escaped(s, true, limit, rest);
    if (rest < s.size()) out += "... (" + std::to_string(s.size()) + " bytes in all)";
    return out;
}

}  // namespace phonglab
