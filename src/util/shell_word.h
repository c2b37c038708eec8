// A word as a POSIX shell reads it back: printed commands (a sweep cell's, --json's) that can be
// pasted into a shell even when a file name has spaces, quotes or bytes that are not UTF-8.
#pragma once

#include <string>
#include <string_view>

namespace phonglab {

// `word` as is when it holds only characters no shell treats specially; else in single quotes;
// and, when it holds control characters or bytes that are not UTF-8, in bash's $'...' with
// those as \xNN (a name with the byte FF had been printed with U+FFFD, naming no file).
std::string shellWord(std::string_view word);

}  // namespace phonglab
