// inotify, non-blocking: one read drains every event queued since the last frame.
#include "platform/file_watcher.h"

#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace phonglab {

FileWatcher::FileWatcher() : fd_(inotify_init1(IN_NONBLOCK | IN_CLOEXEC)) {
    if (fd_ < 0) throw std::runtime_error(std::string("inotify: ") + std::strerror(errno));
}

FileWatcher::~FileWatcher() {
    if (fd_ >= 0) ::close(fd_);
}

FileWatcher::FileWatcher(FileWatcher&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), folders_(std::move(other.folders_)) {}

FileWatcher& FileWatcher::operator=(FileWatcher&& other) noexcept {
    if (this != &other) {
        if (fd_ >= 0) ::close(fd_);
        fd_ = std::exchange(other.fd_, -1);
        folders_ = std::move(other.folders_);
    }
    return *this;
}

void FileWatcher::watch(const std::filesystem::path& folder) {
    // Not IN_MODIFY: a file is read when its writer has closed it, never half written.
    const int wd = inotify_add_watch(fd_, folder.c_str(),
                                     IN_CLOSE_WRITE | IN_MOVED_TO | IN_DELETE | IN_ONLYDIR);
    if (wd < 0) {
        throw std::runtime_error("cannot watch " + folder.string() + ": " + std::strerror(errno));
    }
    folders_[wd] = folder;
}

std::vector<std::filesystem::path> FileWatcher::changes() {
    std::vector<std::filesystem::path> out;
    alignas(inotify_event) char buffer[16384];
    while (true) {
        const ssize_t n = ::read(fd_, buffer, sizeof buffer);
        if (n <= 0) break;  // EAGAIN: nothing more queued
        for (ssize_t at = 0; at < n;) {
            const auto* e = reinterpret_cast<const inotify_event*>(buffer + at);
            at += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
            const auto folder = folders_.find(e->wd);
            if (folder == folders_.end() || e->len == 0) continue;
            const std::filesystem::path path = folder->second / e->name;
            if (std::find(out.begin(), out.end(), path) == out.end()) out.push_back(path);
        }
    }
    return out;
}

bool FileWatcher::waitForChange(std::chrono::microseconds timeout) const {
    pollfd p{fd_, POLLIN, 0};
    const auto ms = std::chrono::ceil<std::chrono::milliseconds>(timeout).count();
    return ::poll(&p, 1, static_cast<int>(std::max<long long>(ms, 0))) > 0;
}

}  // namespace phonglab
