// Staged sets of files and the folders made for them.
#include "image/file_series.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "image/atomic_file.h"
#include "util/signal_cleanup.h"

namespace phonglab {

namespace {
std::string stagedName(const std::string& stage, int i) {
    return stage + "/" + std::to_string(i);
}
}  // namespace

FileSeries::FileSeries(const std::filesystem::path& folder) {
    stage_ = ((folder.empty() ? std::filesystem::path(".") : folder) / ".phonglab-XXXXXX").string();
    signal_cleanup::SignalBlock block;  // made and registered with no signal in between
    if (::mkdtemp(stage_.data()) == nullptr) {
        const int e = errno;
        throw FileCreateError(
            "cannot make a folder in " + folder.string() + ": " + std::strerror(e), e);
    }
    cleanupEntry_ = signal_cleanup::addSeries(stage_);
}

FileSeries::~FileSeries() {
    if (!committed_) {
        for (int i = 0; i < count_; ++i) ::unlink(stagedName(stage_, i).c_str());
        ::rmdir(stage_.c_str());
    }
    signal_cleanup::remove(cleanupEntry_);
}

void FileSeries::write(const std::string& name, std::span<const std::uint8_t> bytes) {
    const std::string path = stagedName(stage_, count_);
    // Counted before it is made, so that a signal while it is written removes it too (unlink
    // of a file not there yet does nothing).
    ++count_;
    signal_cleanup::setCount(cleanupEntry_, count_);
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    int e = fd < 0 ? errno : writeAll(fd, bytes);
    if (fd >= 0 && ::close(fd) != 0 && e == 0) e = errno;
    if (e != 0) throw std::runtime_error("cannot write " + name + ": " + std::strerror(e));
}

void FileSeries::commit(const std::vector<std::string>& names) {
    if (static_cast<int>(names.size()) != count_) {
        throw std::logic_error("FileSeries::commit: a name for each staged file");
    }
    signal_cleanup::SignalBlock block;
    for (int i = 0; i < count_; ++i) {
        if (::rename(stagedName(stage_, i).c_str(), names[static_cast<std::size_t>(i)].c_str()) !=
            0) {
            // Same file system, a folder checked writable: only a fault gets here. What is
            // renamed stays; the rest is removed with the staging folder.
            const int e = errno;
            for (int j = i; j < count_; ++j) ::unlink(stagedName(stage_, j).c_str());
            ::rmdir(stage_.c_str());
            committed_ = true;
            throw std::runtime_error("cannot write " + names[static_cast<std::size_t>(i)] + ": " +
                                     std::strerror(e));
        }
    }
    ::rmdir(stage_.c_str());
    committed_ = true;
    signal_cleanup::remove(cleanupEntry_);
    cleanupEntry_ = -1;
}

MadeFolders::MadeFolders(const std::filesystem::path& folder) {
    std::filesystem::path path = folder.lexically_normal();
    if (!path.empty() && !path.has_filename()) path = path.parent_path();  // "a/b/" is "a/b"
    std::error_code ec;
    std::vector<std::filesystem::path> missing;
    for (std::filesystem::path p = path; !p.empty() && !std::filesystem::exists(p, ec);
         p = p.parent_path()) {
        missing.insert(missing.begin(), p);
        if (p == p.parent_path()) break;
    }
    signal_cleanup::SignalBlock block;
    for (const std::filesystem::path& p : missing) {
        if (::mkdir(p.c_str(), 0777) != 0) {
            const int e = errno;
            removeMade();
            throw std::system_error(e, std::generic_category(), p.string());
        }
        made_.push_back(p);
        signal_cleanup::remove(cleanupEntry_);
        cleanupEntry_ = signal_cleanup::addFolders(p.string(), count());
    }
}

MadeFolders::~MadeFolders() {
    removeMade();
}

void MadeFolders::keep() {
    made_.clear();
    signal_cleanup::remove(cleanupEntry_);
    cleanupEntry_ = -1;
}

void MadeFolders::removeMade() {
    for (auto p = made_.rbegin(); p != made_.rend(); ++p) {
        if (::rmdir(p->c_str()) != 0) break;  // not empty: something else was put there
    }
    made_.clear();
    signal_cleanup::remove(cleanupEntry_);
    cleanupEntry_ = -1;
}

}  // namespace phonglab
