// ProgressBar: "[#####.....] 12/64 cells" on stderr, redrawn in place, only when stderr is a
// terminal (a log or a pipe gets nothing but the final lines).
#pragma once

#include <string>

namespace phonglab {

class ProgressBar {
  public:
    ProgressBar(int total, std::string unit);
    ~ProgressBar();  // ends the line, if one was drawn
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;

    // `done` of total finished.
    void update(int done);

  private:
    int total_;
    std::string unit_;
    bool shown_;
    bool drawn_ = false;
};

}  // namespace phonglab
