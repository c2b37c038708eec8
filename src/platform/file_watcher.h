// FileWatcher: which files of some folders were saved, moved in or removed (Linux inotify),
// asked without blocking once a frame, for live shaders.
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace phonglab {

class FileWatcher {
  public:
    FileWatcher();  // throws std::runtime_error when inotify is not there
    ~FileWatcher();
    FileWatcher(const FileWatcher&) = delete;
    FileWatcher& operator=(const FileWatcher&) = delete;
    FileWatcher(FileWatcher&& other) noexcept;
    FileWatcher& operator=(FileWatcher&& other) noexcept;

    // Watches the files directly in `folder`; throws std::runtime_error naming it.
    void watch(const std::filesystem::path& folder);

    // The paths (folder / name) of the files written and closed, moved in (an editor's save by
    // rename) or removed since the last call, each once, in the order first seen; never blocks.
    std::vector<std::filesystem::path> changes();

    // Sleeps until a watched file changes or `timeout` has passed; true if one changed. The lab
    // waits here instead of sleeping out its frame, so that a save is picked up at once.
    bool waitForChange(std::chrono::microseconds timeout) const;

  private:
    int fd_ = -1;
    std::map<int, std::filesystem::path> folders_;  // by watch descriptor
};

}  // namespace phonglab
