// OutputFile: a file a command will write, checked before any work (a bad name, folder or a
// read-only target is a usage error) and created, as a hidden temporary, only when its bytes are
// ready, so that no failure, crash or kill before then can leave anything behind.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "image/atomic_file.h"

namespace phonglab {

class OutputFile {
  public:
    // `flag` names the option in messages ("-o"); `extension` is required (".png", ".json").
    // Throws UsageError for a wrong extension or a folder where the file cannot be made.
    OutputFile(const std::string& flag, const std::string& path, const std::string& extension);

    // Creates the temporary and writes the bytes (once).
    void write(std::span<const std::uint8_t> bytes);
    // Renames the temporary into place; until then, the target is untouched.
    void commit() { writer_->commit(); }
    const std::string& path() const { return path_; }

  private:
    std::string flag_;
    std::string path_;
    std::unique_ptr<AtomicFileWriter> writer_;
};

// The same checks without creating the file (for files written by other code, like a scene).
void checkOutputPath(const std::string& flag, const std::string& path,
                     const std::string& extension);

}  // namespace phonglab
