// Scene files on disk: bounded reading with errors that name the file, line and JSON path, and
// atomic writing.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "scene/scene.h"

namespace phonglab {

// A scene file is small: a megabyte holds thousands of objects. Larger files, and nesting
// deeper than any scene needs, are refused before they are parsed.
inline constexpr std::size_t kMaxSceneFileBytes = 4u << 20;
inline constexpr int kMaxSceneFileDepth = 16;

// Throws UsageError naming the file: it cannot be read, is too large, is not JSON (with the
// line and column), or describes a bad scene (with the JSON path). Relative mesh file paths are
// made relative to the scene file's folder (saveSceneFile writes them so).
Scene loadSceneFile(const std::filesystem::path& path);

// The same for a scene file's text already read (`label` names it in messages); mesh paths are
// left as written.
Scene parseSceneText(const std::string& text, const std::string& label);

// The text saveSceneFile writes to `path`: sceneJsonText with mesh paths relative to its folder.
// Throws UsageError naming the place of a name that is not UTF-8 (JSON cannot hold it).
std::string sceneFileText(const std::filesystem::path& path, const Scene& scene);

// Writes sceneFileText(path, scene) to path atomically. Throws std::runtime_error naming the
// path.
void saveSceneFile(const std::filesystem::path& path, const Scene& scene);

}  // namespace phonglab
