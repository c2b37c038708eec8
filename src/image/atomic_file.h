// Writing a file so that readers see either the old file, no file, or the whole new one.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace phonglab {

// Writes bytes to a temporary file beside path, then renames it over path. Throws
// std::runtime_error naming the path and the system's reason; on failure nothing is left behind.
void writeFileAtomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);

// Empty when a file could be created in path's folder, else the reason it could not
// (no such folder, not a folder, not writable). Does not create anything.
std::string whyOutputFolderUnusable(const std::filesystem::path& path);

}  // namespace phonglab
