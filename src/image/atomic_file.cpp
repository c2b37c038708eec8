// Temp-file-then-rename writes.
#include "image/atomic_file.h"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <string>

namespace phonglab {

namespace {
// Signal handlers get no context, so the pending temporary files are kept here, in a form a
// handler may use (unlink is async-signal-safe; std::string is not). One slot a writer that is
// open: `render --save-scene` has two at once, a sweep its sheet and its --json; a single slot
// lost the first when the second was made, and a signal then left it behind.
constexpr int kPendingSlots = 16;
// A slot is free (0), being filled (1) or holds a path (2); lock-free atomics are safe in a
// signal handler, and two threads never fill one slot.
struct PendingSlot {
    char path[4096];
    std::atomic<int> state{0};
};
static_assert(std::atomic<int>::is_always_lock_free);
PendingSlot pending[kPendingSlots];

// Called with the signals blocked (the constructor), so a handler never sees half a path.
void setPending(const std::string& path) {
    if (path.size() >= sizeof pending[0].path) return;
    for (PendingSlot& slot : pending) {
        int expected = 0;
        if (!slot.state.compare_exchange_strong(expected, 1)) continue;
        std::memcpy(slot.path, path.c_str(), path.size() + 1);
        slot.state.store(2);
        return;
    }
}

void clearPending(const std::string& path) {
    for (PendingSlot& slot : pending) {
        if (slot.state.load() == 2 && path == slot.path) slot.state.store(0);
    }
}

extern "C" void removePendingAndDie(int sig) {
    for (PendingSlot& slot : pending) {
        if (slot.state.load() == 2) ::unlink(slot.path);
    }
    std::signal(sig, SIG_DFL);
    std::raise(sig);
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

AtomicFileWriter::AtomicFileWriter(std::filesystem::path target) : target_(std::move(target)) {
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
    temp_ = (folderOf(target_) / ".phonglab-XXXXXX").string();
    // No signal may arrive between creating the file and recording it for the signal handler.
    sigset_t block, previous;
    sigemptyset(&block);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&block, sig);
    pthread_sigmask(SIG_BLOCK, &block, &previous);
    fd_ = ::mkstemp(temp_.data());
    const int createErrno = errno;
    if (fd_ >= 0) setPending(temp_);
    pthread_sigmask(SIG_SETMASK, &previous, nullptr);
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
        clearPending(temp_);
        throw FileCreateError("cannot set permissions of " + temp_ + ": " + std::strerror(e), e);
    }
}

AtomicFileWriter::~AtomicFileWriter() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_) ::unlink(temp_.c_str());
    clearPending(temp_);
}

void AtomicFileWriter::fail(const char* what) {
    const std::string reason = std::strerror(errno);
    throw std::runtime_error(std::string(what) + " " + target_.string() + ": " + reason);
}

void AtomicFileWriter::write(std::span<const std::uint8_t> bytes) {
    std::size_t written = 0;
    while (written < bytes.size()) {
        const ssize_t n = ::write(fd_, bytes.data() + written, bytes.size() - written);
        if (n < 0) {
            if (errno == EINTR) continue;
            fail("cannot write");
        }
        written += static_cast<std::size_t>(n);
    }
}

void AtomicFileWriter::commit() {
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail("cannot write");
    if (::rename(temp_.c_str(), target_.c_str()) != 0) fail("cannot write");
    committed_ = true;
    clearPending(temp_);
}

void removeTemporaryFileOnSignals() {
    // Past the file size limit (ulimit -f) a write fails with EFBIG, reported and cleaned up
    // as a full disk is, instead of SIGXFSZ killing the process with no word and a temporary
    // left behind.
    std::signal(SIGXFSZ, SIG_IGN);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
        // A signal the parent set to be ignored (`nohup` ignores SIGHUP) stays ignored.
        struct sigaction current {};
        if (::sigaction(sig, nullptr, &current) == 0 && current.sa_handler == SIG_IGN) continue;
        std::signal(sig, removePendingAndDie);
    }
}

void writeFileAtomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
    AtomicFileWriter out(path);
    out.write(bytes);
    out.commit();
}

}  // namespace phonglab
