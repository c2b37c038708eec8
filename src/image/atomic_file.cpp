// Temp-file-then-rename writes.
#include "image/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace phonglab {

namespace {
std::filesystem::path folderOf(const std::filesystem::path& path) {
    const auto parent = path.parent_path();
    return parent.empty() ? std::filesystem::path(".") : parent;
}
}  // namespace

std::string whyOutputFolderUnusable(const std::filesystem::path& path) {
    const auto folder = folderOf(path);
    std::error_code ec;
    const auto status = std::filesystem::status(folder, ec);
    if (!std::filesystem::exists(status))
        return "folder " + folder.string() + " does not exist";
    if (!std::filesystem::is_directory(status))
        return folder.string() + " is not a folder";
    if (::access(folder.c_str(), W_OK | X_OK) != 0) {
        return "folder " + folder.string() + " is not writable";
    }
    if (std::filesystem::is_directory(std::filesystem::status(path, ec))) {
        return path.string() + " is a folder";
    }
    return {};
}

void writeFileAtomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
    // Hidden, beside the target (rename is atomic only within one file system).
    std::string name = ".";
    name += path.filename().string();
    name += ".XXXXXX";
    std::string temp = (folderOf(path) / name).string();
    const int fd = ::mkstemp(temp.data());
    if (fd < 0) {
        throw std::runtime_error("cannot create a temporary file for " + path.string() + ": " +
                                 std::strerror(errno));
    }
    auto fail = [&](const char* what) {
        const std::string reason = std::strerror(errno);
        ::close(fd);
        ::unlink(temp.c_str());
        throw std::runtime_error(std::string(what) + " " + path.string() + ": " + reason);
    };
    std::size_t written = 0;
    while (written < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            fail("cannot write");
        }
        written += static_cast<std::size_t>(n);
    }
    // mkstemp makes the file 0600; an image is for sharing, so give it the usual umask'd mode.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    if (::fchmod(fd, 0666 & ~mask) != 0)
        fail("cannot set permissions of");
    if (::close(fd) != 0) {
        ::unlink(temp.c_str());
        throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno));
    }
    if (::rename(temp.c_str(), path.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        ::unlink(temp.c_str());
        throw std::runtime_error("cannot write " + path.string() + ": " + reason);
    }
}

}  // namespace phonglab
