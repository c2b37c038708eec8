// FfmpegPipe: Debian's ffmpeg program, fed raw RGBA frames through a pipe, writing an MP4
// (H.264) or a GIF (one palette made for the whole film) into a file it is handed open.
#pragma once

#include <sys/types.h>

#include <cstdio>
#include <string>

#include "image/image.h"

namespace phonglab {

enum class FilmFormat { Mp4, Gif };

// Whether an `ffmpeg` program is on the PATH.
bool ffmpegFound();

class FfmpegPipe {
  public:
    // Starts ffmpeg writing the file open as `output` (a regular file, truncated; ffmpeg gets it
    // as its fd 3) from frames of width x height at `fps` frames a second; throws
    // std::runtime_error when it cannot be started. `name` is the film's, for messages.
    FfmpegPipe(int output, const std::string& name, FilmFormat format, int width, int height,
               double fps);
    ~FfmpegPipe();  // stops ffmpeg if finish() was not reached
    FfmpegPipe(const FfmpegPipe&) = delete;
    FfmpegPipe& operator=(const FfmpegPipe&) = delete;

    // One frame, rows top first; throws std::runtime_error with ffmpeg's own message when it
    // has stopped.
    void frame(const Image& img);
    // Ends the input and waits for ffmpeg; throws with its message when it failed.
    void finish();

  private:
    [[noreturn]] void failed(const std::string& what);
    std::string name_;
    pid_t pid_ = -1;
    int input_ = -1;            // the pipe to ffmpeg's stdin
    std::FILE* log_ = nullptr;  // ffmpeg's stderr
    int width_, height_;
};

}  // namespace phonglab
