// Spawning ffmpeg with posix_spawn, its stdin a pipe and its stderr a temporary file (a file, not
// a pipe, so that a chatty ffmpeg can never block while phonglab is blocked writing frames).
#include "cli/ffmpeg_pipe.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace phonglab {

namespace {
constexpr const char* kOutputName = "/dev/fd/3";
}  // namespace

bool ffmpegFound() {
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
    for (std::string dir; std::getline(dirs, dir, ':');) {
        const auto candidate = std::filesystem::path(dir.empty() ? "." : dir) / "ffmpeg";
        if (::access(candidate.c_str(), X_OK) == 0) return true;
    }
    return false;
}

FfmpegPipe::FfmpegPipe(int output, const std::string& name, FilmFormat format, int width,
                       int height, double fps)
    : name_(name), width_(width), height_(height) {
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    std::ostringstream rate;
    rate << fps;
    // -xerror: a write that fails (a full disk) ends ffmpeg with an error; without it a GIF's
    // failed trailer was an exit 0 and a cut-off film put in place.
    std::vector<std::string> args = {
        "ffmpeg", "-hide_banner", "-loglevel", "error",    "-xerror", "-nostdin",
        "-y",     "-f",           "rawvideo",  "-pix_fmt", "rgba",    "-s",
        size,     "-framerate",   rate.str(),  "-i",       "pipe:0"};
    if (format == FilmFormat::Mp4) {
        // yuv420p: what every player decodes; faststart: playable while it downloads.
        for (const char* a : {"-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "18", "-movflags",
                              "+faststart", "-f", "mp4"}) {
            args.emplace_back(a);
        }
    } else {
        // One palette for the whole film, made from every frame, so that the colours hold still.
        for (const char* a :
             {"-vf", "split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse", "-loop", "0",
              "-f", "gif"}) {
            args.emplace_back(a);
        }
    }
    // The film goes to the file phonglab opened, passed as fd 3, not to a name ffmpeg opens:
    // an ffmpeg that outlives a killed phonglab (it was still starting) then writes into a
    // file that is already unlinked, where by name it made the temporary again, a leftover.
    // /dev/fd/3 is a file to ffmpeg, so it can seek (an MP4's faststart needs it).
    args.emplace_back(kOutputName);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0)
        failed(std::string("cannot make a pipe: ") + std::strerror(errno));
    log_ = std::tmpfile();
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, output, 3);
    if (log_ != nullptr) posix_spawn_file_actions_adddup2(&actions, fileno(log_), STDERR_FILENO);
    const int rc = posix_spawnp(&pid_, "ffmpeg", &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[0]);
    input_ = fds[1];
    if (rc != 0) {
        // The destructor does not run for a constructor that throws: close what is open here.
        pid_ = -1;
        ::close(input_);
        input_ = -1;
        if (log_ != nullptr) std::fclose(log_);
        log_ = nullptr;
        throw std::runtime_error(std::string("cannot start ffmpeg: ") + std::strerror(rc) +
                                 " (install Debian's ffmpeg, or write a PNG sequence: -o "
                                 "frames/%04d.png)");
    }
    // A write to a pipe whose reader is gone must be an error to report, not a silent death.
    ::signal(SIGPIPE, SIG_IGN);
}

FfmpegPipe::~FfmpegPipe() {
    if (input_ >= 0) ::close(input_);
    if (pid_ > 0) {
        ::kill(pid_, SIGTERM);
        ::waitpid(pid_, nullptr, 0);
    }
    if (log_ != nullptr) std::fclose(log_);
}

void FfmpegPipe::failed(const std::string& what) {
    std::string message = what;
    if (log_ != nullptr) {
        std::fflush(log_);
        std::rewind(log_);
        std::string text;
        char buffer[512];
        while (std::fgets(buffer, sizeof buffer, log_) != nullptr) text += buffer;
        while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
        // ffmpeg knows the film as the fd it was handed; the user knows it by its name.
        for (std::size_t at; (at = text.find(kOutputName)) != std::string::npos;) {
            text.replace(at, std::strlen(kOutputName), name_);
        }
        if (!text.empty()) message += ": " + text;
    }
    throw std::runtime_error(message);
}

void FfmpegPipe::frame(const Image& img) {
    if (img.width() != width_ || img.height() != height_) {
        throw std::logic_error("a film's frames must all have one size");
    }
    const auto* p = img.bytes();
    std::size_t left = static_cast<std::size_t>(img.width()) * img.height() * 4;
    while (left > 0) {
        const ssize_t n = ::write(input_, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            ::close(input_);
            input_ = -1;
            int status = 0;
            while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
            }
            pid_ = -1;
            failed("ffmpeg stopped taking frames");
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
}

void FfmpegPipe::finish() {
    ::close(input_);
    input_ = -1;
    int status = 0;
    pid_t waited = -1;
    while ((waited = ::waitpid(pid_, &status, 0)) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    if (waited < 0) failed(std::string("cannot wait for ffmpeg: ") + std::strerror(errno));
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        failed(WIFEXITED(status)
                   ? "ffmpeg failed (exit " + std::to_string(WEXITSTATUS(status)) + ")"
                   : "ffmpeg was killed");
    }
}

}  // namespace phonglab
