// Output files: the name checked, the folder checked, the temporary created up front.
#include "cli/output_file.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <filesystem>

#include "scene/usage_error.h"

namespace phonglab {

namespace {
bool endsWith(const std::string& name, const std::string& extension) {
    if (name.size() <= extension.size()) return false;
    std::string ext = name.substr(name.size() - extension.size());
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == extension;
}
}  // namespace

void checkOutputPath(const std::string& flag, const std::string& path,
                     const std::string& extension) {
    if (!endsWith(path, extension)) {
        throw UsageError(flag, path, "a file name ending in " + extension);
    }
    // A folder entry holds at most 255 bytes (NAME_MAX on Linux's file systems); a longer name
    // failed only at the rename, as a run-time error.
    if (std::filesystem::path(path).filename().string().size() > 255) {
        throw UsageError(flag, path, "a file name of at most 255 bytes");
    }
    if (const std::string why = whyOutputFolderUnusable(path); !why.empty()) {
        throw UsageError(flag, path, "a file in an existing, writable folder (" + why + ")");
    }
}

OutputFile::OutputFile(const std::string& flag, const std::string& path,
                       const std::string& extension)
    : flag_(flag), path_(path) {
    checkOutputPath(flag, path, extension);
}

void OutputFile::write(std::span<const std::uint8_t> bytes) {
    const std::string& flag = flag_;
    const std::string& path = path_;
    try {
        writer_ = std::make_unique<AtomicFileWriter>(path);
    } catch (const FileCreateError& e) {
        // A folder the user cannot write to is a bad flag; a full disk or too many open files is
        // a failure at run time.
        switch (e.code) {
            case EACCES:
            case EPERM:
            case EROFS:
            case ENOENT:
            case ENOTDIR:
            case ENAMETOOLONG:
            case EISDIR:
            case ELOOP:
                throw UsageError(flag, path,
                                 std::string("a file in a writable folder (") + e.what() + ")");
            default:
                throw;
        }
    }
    writer_->write(bytes);
}

}  // namespace phonglab
