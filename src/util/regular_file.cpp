// Bounded reads of regular files, through the file descriptor that was checked.
#include "util/regular_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace phonglab {

std::string sizeText(std::size_t bytes) {
    if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
    if (bytes >= (1u << 10) && bytes % (1u << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
    return std::to_string(bytes) + " bytes";
}

namespace {
std::string typeName(mode_t mode) {
    if (S_ISDIR(mode)) return "is a folder, not a file";
    if (S_ISFIFO(mode)) return "is a FIFO (named pipe), not a regular file";
    if (S_ISSOCK(mode)) return "is a socket, not a regular file";
    if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device, not a regular file";
    return "is not a regular file";
}

// Closes the descriptor however the read ends.
struct Fd {
    int fd;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};
}  // namespace

std::string readRegularFile(const std::filesystem::path& path, std::size_t maxBytes,
                            const std::string& what) {
    const std::string name = path.string();
    const Fd file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
    if (file.fd < 0) {
        const int e = errno;
        if (e == ENOENT) throw InputFileError(name, "no such file");
        if (e == ELOOP) throw InputFileError(name, "a loop of symbolic links, no file");
        throw InputFileError(name, std::string("cannot be read: ") + std::strerror(e));
    }
    struct stat st {};
    if (::fstat(file.fd, &st) != 0) {
        throw InputFileError(name, std::string("cannot be read: ") + std::strerror(errno));
    }
    if (!S_ISREG(st.st_mode)) throw InputFileError(name, typeName(st.st_mode));
    const std::string tooLarge =
        "larger than " + sizeText(maxBytes) + "; " + what + " is read up to that size";
    if (static_cast<std::uintmax_t>(st.st_size) > maxBytes) throw InputFileError(name, tooLarge);
    // A regular file: reads never block, so O_NONBLOCK can stay. At most one byte past the cap
    // is read, as a size from stat can lie (/proc) or grow.
    std::string bytes(static_cast<std::size_t>(st.st_size) + 1, '\0');
    std::size_t got = 0;
    for (;;) {
        if (got == bytes.size()) {
            if (bytes.size() > maxBytes) break;
            bytes.resize(std::min(maxBytes + 1, std::max<std::size_t>(bytes.size() * 2, 4096)));
        }
        const ssize_t n = ::read(file.fd, bytes.data() + got, bytes.size() - got);
        if (n < 0) {
            if (errno == EINTR) continue;
            const int e = errno;
            // A folder opened as a file reads as EISDIR on some systems; fstat caught it here.
            throw InputFileError(name, std::string("cannot be read: ") + std::strerror(e));
        }
        if (n == 0) break;
        got += static_cast<std::size_t>(n);
    }
    if (got > maxBytes) throw InputFileError(name, tooLarge);
    bytes.resize(got);
    return bytes;
}

}  // namespace phonglab
