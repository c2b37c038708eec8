// Writing a file so that readers see either the old file, no file, or the whole new one.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>

namespace phonglab {

// Creating the temporary file failed; `code` is the errno (EACCES, ENOENT, ENOSPC...).
class FileCreateError : public std::runtime_error {
  public:
    FileCreateError(const std::string& what, int errnoValue)
        : std::runtime_error(what), code(errnoValue) {}
    int code;
};

// How long a temporary exists: from when its bytes are ready (hidden, .phonglab-XXXXXX), or for
// the whole run (a film that ffmpeg streams into: .phonglab-partial-PID-XXXXXX, which SIGKILL
// can leave behind and removeStalePartialFiles removes).
enum class TemporaryLifetime { BytesReady, WholeRun };

// A temporary file beside the target (of a symlink, its target), renamed over it by commit(),
// removed if never committed. Create it when the bytes are ready, so that a crash before then
// leaves nothing behind.
class AtomicFileWriter {
  public:
    // Throws FileCreateError naming the path and the system's reason.
    explicit AtomicFileWriter(std::filesystem::path target,
                              TemporaryLifetime lifetime = TemporaryLifetime::BytesReady);
    ~AtomicFileWriter();
    AtomicFileWriter(const AtomicFileWriter&) = delete;
    AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

    void write(std::span<const std::uint8_t> bytes);
    void commit();
    // The temporary's path, for a program that writes the file itself (ffmpeg): it may replace
    // the contents; commit() still renames it into place.
    const std::string& temporaryPath() const { return temp_; }
    // The temporary, open for reading and writing, for a program that is handed it (ffmpeg).
    int fd() const { return fd_; }

  private:
    [[noreturn]] void fail(const char* what);
    std::filesystem::path target_;
    std::string temp_;
    int fd_ = -1;
    bool committed_ = false;
    int cleanupEntry_ = -1;  // its entry in the signal handler's list
};

// Writes all of `bytes` to `fd`, through short writes and EINTR; 0, or the errno that stopped it.
int writeAll(int fd, std::span<const std::uint8_t> bytes);

// Removes the partial films (TemporaryLifetime::WholeRun) in the folder of `target` left by
// writers that are no longer running (SIGKILL, a power cut); a running one's are kept.
void removeStalePartialFiles(const std::filesystem::path& target);

// Writes bytes to a temporary file beside path, then renames it over path. Throws
// std::runtime_error naming the path and the system's reason; on failure nothing is left behind.
void writeFileAtomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);

// Empty when the file could be written, else the reason it could not (no such folder, not a
// folder, not writable, the target a folder or read-only). Does not create anything.
std::string whyOutputFolderUnusable(const std::filesystem::path& path);

}  // namespace phonglab
