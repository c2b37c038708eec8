// Edit distance and the leftover-argument message.
#include "util/suggest.h"

#include <algorithm>

namespace phonglab {

namespace {
std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = up;
        }
    }
    return row[b.size()];
}
}  // namespace

std::optional<std::string> nearest(const std::string& word,
                                   const std::vector<std::string>& candidates) {
    std::optional<std::string> best;
    std::size_t bestDistance = std::max<std::size_t>(2, word.size() / 3) + 1;
    for (const std::string& c : candidates) {
        const std::size_t d = editDistance(word, c);
        if (d < bestDistance) {
            bestDistance = d;
            best = c;
        }
    }
    return best;
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates) {
    const auto n = nearest(word, candidates);
    return n ? " (did you mean " + *n + "?)" : "";
}

std::string leftoverMessage(const std::vector<std::string>& leftover,
                            const std::vector<std::string>& flags,
                            const std::vector<std::string>& commands) {
    const std::string& first = leftover.front();
    const bool isFlag = first.size() > 1 && first[0] == '-';
    const std::string word = first.substr(0, first.find('='));
    std::string msg = (isFlag ? "unknown flag " : "unexpected argument ") + first;
    if (const auto n = nearest(word, isFlag ? flags : commands)) {
        msg += " (did you mean " + *n + "?)";
    }
    if (leftover.size() > 1) {
        msg += "; also not expected:";
        for (std::size_t i = 1; i < leftover.size(); ++i) msg += " " + leftover[i];
    }
    return msg;
}

}  // namespace phonglab
