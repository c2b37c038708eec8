// Reading a file the user named: a regular file only, never more than a stated size. A FIFO
// would block forever and /dev/zero never end; both are refused by type before any read.
#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace phonglab {

// "PATH: reason", with the reason alone in reason() for callers that word their own message.
class InputFileError : public std::runtime_error {
  public:
    InputFileError(const std::string& path, const std::string& reason)
        : std::runtime_error(path + ": " + reason), reason_(reason) {}
    const std::string& reason() const { return reason_; }

  private:
    std::string reason_;
};

// "4 MiB", "512 KiB", "100 bytes": a cap as --help and messages state it.
std::string sizeText(std::size_t bytes);

// The whole of `path`, which must be a regular file (or a link to one) of at most `maxBytes`.
// Opened without blocking (a FIFO's open does not wait for a writer), its type taken from the
// open file, so that nothing can swap it in between. Throws InputFileError: no such file, a
// symlink loop, a folder, a FIFO, a device or socket, larger than the cap (also for a file that
// grows while it is read), or the system's reason it cannot be read. `what` names the kind of
// file in the size message ("a PNG file").
std::string readRegularFile(const std::filesystem::path& path, std::size_t maxBytes,
                            const std::string& what);

}  // namespace phonglab
