// UTF-8 text and bytes that are not: file names are bytes, JSON holds only UTF-8.
#pragma once

#include <string>
#include <string_view>

namespace phonglab {

// Whether `s` is well-formed UTF-8 (no overlong forms, surrogates or code points past U+10FFFF).
bool isUtf8(std::string_view s);

// `s` with each byte that is not part of well-formed UTF-8 written as \xNN, for messages.
std::string escapeNonUtf8(std::string_view s);

}  // namespace phonglab
