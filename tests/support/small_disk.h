// A small tmpfs mounted on a test's folder: a full disk, or a read-only one, for real (root only;
// a test skips where it cannot mount). Unmounted when it goes out of scope.
#pragma once

#include <filesystem>
#include <string>

#include "support/run_process.h"

namespace phonglab::test {

class SmallDisk {
  public:
    // Mounts a tmpfs of `size` ("16k") on `dir`; mounted() says whether it worked, why() why not.
    SmallDisk(std::filesystem::path dir, const std::string& size) : dir_(std::move(dir)) {
        const auto r =
            runProcess("/bin/mount", {"-t", "tmpfs", "-o", "size=" + size, "tmpfs", dir_.string()});
        mounted_ = r.exitCode == 0;
        why_ = r.err;
    }
    ~SmallDisk() {
        if (mounted_) runProcess("/bin/umount", {dir_.string()});
    }
    SmallDisk(const SmallDisk&) = delete;
    SmallDisk& operator=(const SmallDisk&) = delete;

    bool mounted() const { return mounted_; }
    const std::string& why() const { return why_; }
    // Remounts it read-only; false when that failed.
    bool makeReadOnly() {
        return runProcess("/bin/mount", {"-o", "remount,ro", dir_.string()}).exitCode == 0;
    }

  private:
    std::filesystem::path dir_;
    bool mounted_ = false;
    std::string why_;
};

}  // namespace phonglab::test
