// Temp-file-then-rename writes.
#include "image/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>

#include "util/signal_cleanup.h"

namespace phonglab {

namespace {
const std::string kPartialPrefix = ".phonglab-partial-";

std::optional<pid_t> parsePid(const std::string& text) {
    int value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || value <= 0) return std::nullopt;
    return static_cast<pid_t>(value);
}

std::filesystem::path folderOf(const std::filesystem::path& path) {
    const auto parent = path.parent_path();
    return parent.empty() ? std::filesystem::path(".") : parent;
}
}  // namespace

std::string whyOutputFolderUnusable(const std::filesystem::path& path) {
    const auto folder = folderOf(path);
    std::error_code ec;
    const auto status = std::filesystem::status(folder, ec);
    if (!std::filesystem::exists(status)) return "folder " + folder.string() + " does not exist";
    if (!std::filesystem::is_directory(status)) return folder.string() + " is not a folder";
    if (::access(folder.c_str(), W_OK | X_OK) != 0) {
        return "folder " + folder.string() + " is not writable";
    }
    const auto target = std::filesystem::status(path, ec);
    if (std::filesystem::is_directory(target)) return path.string() + " is a folder";
    // A read-only file is not replaced, as `cp` would not write it; for root, whom permissions do
    // not stop, a file with no write bit at all counts as read-only too.
    if (std::filesystem::exists(target)) {
        const auto perms = target.permissions();
        const bool noWriteBit =
            (perms & (std::filesystem::perms::owner_write | std::filesystem::perms::group_write |
                      std::filesystem::perms::others_write)) == std::filesystem::perms::none;
        if (::access(path.c_str(), W_OK) != 0 || noWriteBit) {
            return path.string() + " is read-only";
        }
    }
    return {};
}

AtomicFileWriter::AtomicFileWriter(std::filesystem::path target, TemporaryLifetime lifetime)
    : target_(std::move(target)) {
    // -o onto a symlink writes its target, as `cp` does, rather than replacing the link.
    // A dangling link too: its target is made (weakly_canonical alone stops at a link whose
    // target does not exist, and the rename then replaced the link with a file). Links are
    // followed one by one, as the kernel does, up to its limit of 40.
    std::error_code ec;
    for (int hops = 0; hops < 40; ++hops) {
        if (!std::filesystem::is_symlink(std::filesystem::symlink_status(target_, ec))) break;
        const std::filesystem::path link = std::filesystem::read_symlink(target_, ec);
        if (ec) break;
        target_ = link.is_absolute() ? link : target_.parent_path() / link;
    }
    if (std::filesystem::is_symlink(std::filesystem::symlink_status(target_, ec))) {
        throw FileCreateError(target_.string() + ": " + std::strerror(ELOOP), ELOOP);
    }
    if (std::filesystem::path resolved = std::filesystem::weakly_canonical(target_, ec); !ec) {
        target_ = std::move(resolved);
    }
    // Hidden, beside the target (rename is atomic only within one file system), and of a fixed
    // length: a target name of up to 255 bytes, the most a folder entry takes, leaves room.
    // A temporary that lives as long as the run (a film's) says so in its name and whose it
    // is, so that one left by SIGKILL is known for what it is and removed by the next run.
    temp_ = (folderOf(target_) / (lifetime == TemporaryLifetime::WholeRun
                                      ? kPartialPrefix + std::to_string(::getpid()) + "-XXXXXX"
                                      : std::string(".phonglab-XXXXXX")))
                .string();
    int createErrno = 0;
    {
        // No signal may arrive between creating the file and recording it for the handler.
        signal_cleanup::SignalBlock block;
        fd_ = ::mkostemp(temp_.data(), O_CLOEXEC);  // not inherited by ffmpeg, but as its fd 3
        createErrno = errno;
        if (fd_ >= 0) cleanupEntry_ = signal_cleanup::addFile(temp_);
    }
    if (fd_ < 0) {
        throw FileCreateError("cannot create a file in the folder of " + target_.string() + ": " +
                                  std::strerror(createErrno),
                              createErrno);
    }
    // mkstemp makes the file 0600; an image is for sharing, so give it the usual umask'd mode.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    if (::fchmod(fd_, 0666 & ~mask) != 0) {
        // The destructor does not run for a constructor that throws: clean up here.
        const int e = errno;
        ::close(fd_);
        ::unlink(temp_.c_str());
        signal_cleanup::remove(cleanupEntry_);
        throw FileCreateError("cannot set permissions of " + temp_ + ": " + std::strerror(e), e);
    }
}

AtomicFileWriter::~AtomicFileWriter() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_) ::unlink(temp_.c_str());
    signal_cleanup::remove(cleanupEntry_);
}

void AtomicFileWriter::fail(const char* what) {
    const std::string reason = std::strerror(errno);
    throw std::runtime_error(std::string(what) + " " + target_.string() + ": " + reason);
}

int writeAll(int fd, std::span<const std::uint8_t> bytes) {
    std::size_t written = 0;
    while (written < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
        if (n < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        written += static_cast<std::size_t>(n);
    }
    return 0;
}

void AtomicFileWriter::write(std::span<const std::uint8_t> bytes) {
    if (const int e = writeAll(fd_, bytes); e != 0) {
        errno = e;
        fail("cannot write");
    }
}

void AtomicFileWriter::commit() {
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail("cannot write");
    if (::rename(temp_.c_str(), target_.c_str()) != 0) fail("cannot write");
    committed_ = true;
    signal_cleanup::remove(cleanupEntry_);
}

void removeStalePartialFiles(const std::filesystem::path& target) {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(folderOf(target), ec)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind(kPartialPrefix, 0) != 0) continue;
        const std::size_t dash = name.find('-', kPartialPrefix.size());
        if (dash == std::string::npos) continue;
        const auto pid = parsePid(name.substr(kPartialPrefix.size(), dash - kPartialPrefix.size()));
        // Only a dead writer's: a film being made by a process still running is left alone.
        if (pid && ::kill(*pid, 0) != 0 && errno == ESRCH) {
            std::filesystem::remove(entry.path(), ec);
        }
    }
}

void writeFileAtomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
    AtomicFileWriter out(path);
    out.write(bytes);
    out.commit();
}

}  // namespace phonglab
