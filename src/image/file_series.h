// Files written as one set (a film's PNG frames): staged in a hidden folder and renamed into place
// together, or none of them; and the folders made for them, removed again when the set fails.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace phonglab {

// The staged files of one set, in a hidden folder (.phonglab-XXXXXX) inside `folder`, where
// they will go. Until commit() nothing outside the staging folder changes; a failure, an
// exception or SIGINT/SIGTERM/SIGHUP/SIGQUIT before then removes every staged file and the folder.
class FileSeries {
  public:
    // Throws FileCreateError naming the folder and the system's reason.
    explicit FileSeries(const std::filesystem::path& folder);
    ~FileSeries();
    FileSeries(const FileSeries&) = delete;
    FileSeries& operator=(const FileSeries&) = delete;

    // Stages the next file (the first is file 0). Throws std::runtime_error naming `name`, the
    // file it will become, and the reason (a full disk, EFBIG).
    void write(const std::string& name, std::span<const std::uint8_t> bytes);
    int size() const { return count_; }
    // Renames staged file i onto names[i] for every i (names.size() == size()), with the cleanup
    // signals held off so that the set is not cut in two, and removes the staging folder.
    void commit(const std::vector<std::string>& names);

  private:
    std::string stage_;
    int count_ = 0;
    int cleanupEntry_ = -1;
    bool committed_ = false;
};

// The folders of `folder` that do not exist yet, made now; removed again, deepest first and only
// while empty, by the destructor or a cleanup signal unless keep() was called. Throws
// std::system_error when a folder cannot be made (what() names it and the reason).
class MadeFolders {
  public:
    explicit MadeFolders(const std::filesystem::path& folder);
    ~MadeFolders();
    MadeFolders(const MadeFolders&) = delete;
    MadeFolders& operator=(const MadeFolders&) = delete;

    void keep();
    int count() const { return static_cast<int>(made_.size()); }

  private:
    void removeMade();
    std::vector<std::filesystem::path> made_;  // outermost first
    int cleanupEntry_ = -1;
};

}  // namespace phonglab
