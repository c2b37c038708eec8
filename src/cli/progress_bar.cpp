// A text progress bar for terminals.
#include "cli/progress_bar.h"

#include <unistd.h>

#include <cstdio>

namespace phonglab {

ProgressBar::ProgressBar(int total, std::string unit)
    : total_(total), unit_(std::move(unit)), shown_(isatty(STDERR_FILENO) == 1) {}

ProgressBar::~ProgressBar() {
    if (drawn_) std::fputc('\n', stderr);
}

void ProgressBar::update(int done) {
    if (!shown_ || total_ <= 0) return;
    constexpr int kWidth = 30;
    const int filled = done * kWidth / total_;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(kWidth - filled), '.');
    std::fprintf(stderr, "\r[%s] %d/%d %s", bar.c_str(), done, total_, unit_.c_str());
    std::fflush(stderr);
    drawn_ = true;
}

}  // namespace phonglab
