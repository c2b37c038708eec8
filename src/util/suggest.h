// Unknown words on the command line: the nearest real flag or command, and one clear message.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace phonglab {

// The candidate closest to `word` by edit distance, if it is close enough to be a typo.
std::optional<std::string> nearest(const std::string& word,
                                   const std::vector<std::string>& candidates);

// " (did you mean gouraud?)" when `word` is a typo of one of them, else "": for a refused value.
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates);

// "unknown flag --shinyness (did you mean --shininess?); also not expected: a, b" for the
// arguments left over, in the order given.
std::string leftoverMessage(const std::vector<std::string>& leftover,
                            const std::vector<std::string>& flags,
                            const std::vector<std::string>& commands);

}  // namespace phonglab
