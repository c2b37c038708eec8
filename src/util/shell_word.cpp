// Shell quoting for printed commands.
#include "util/shell_word.h"

#include <cstdio>

#include "util/utf8.h"

namespace phonglab {

std::string shellWord(std::string_view word) {
    auto plain = [](unsigned char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               std::string_view("_@%+=:,./-").find(static_cast<char>(c)) != std::string_view::npos;
    };
    bool allPlain = !word.empty();
    bool needsEscapes = false;
    for (const char ch : word) {
        const auto c = static_cast<unsigned char>(ch);
        allPlain = allPlain && plain(c);
        needsEscapes = needsEscapes || c < 0x20 || c == 0x7F;
    }
    if (allPlain) return std::string(word);
    if (!needsEscapes && isUtf8(word)) {
        std::string out = "'";
        for (const char ch : word) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
        return out + "'";
    }
    // $'...': every byte past ASCII and every control character as \xNN (bash writes the byte
    // back, so UTF-8 text comes back as it was), the quote and the backslash escaped.
    std::string out = "$'";
    for (const char ch : word) {
        const auto c = static_cast<unsigned char>(ch);
        if (c < 0x20 || c >= 0x7F) {
            char hex[5];
            std::snprintf(hex, sizeof hex, "\\x%02X", c);
            out += hex;
        } else if (ch == '\'' || ch == '\\') {
            out += '\\';
            out += ch;
        } else {
            out += ch;
        }
    }
    return out + "'";
}

}  // namespace phonglab
