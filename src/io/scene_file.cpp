// Reading and writing scene files.
#include "io/scene_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <vector>

#include <nlohmann/json.hpp>

#include "image/atomic_file.h"
#include "image/builtin_maps.h"
#include "scene/scene_json.h"
#include "scene/usage_error.h"
#include "util/regular_file.h"

namespace phonglab {

namespace {

// A map that is a file's path (not none, not a built-in).
bool isMapFile(const std::string& map) {
    return !map.empty() && !map.starts_with(kBuiltinPrefix);
}

// The 1-based line and column of a byte offset.
std::pair<std::size_t, std::size_t> lineAndColumn(const std::string& text, std::size_t byte) {
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return {line, column};
}

// nlohmann's message after its "[json.exception.parse_error.101] parse error at ...: " prefix.
std::string reason(const std::string& what) {
    const std::size_t colon = what.find(": ");
    std::string r = colon == std::string::npos ? what : what.substr(colon + 2);
    return r;
}

// A key given twice in one object, by its JSON pointer.
struct DuplicateKey {
    std::string pointer;
};

// Follows the parser's events to know each value's JSON pointer, and throws DuplicateKey for a
// key an object already has: nlohmann keeps the last of two silently.
class KeyTracker {
  public:
    void see(nlohmann::json::parse_event_t event, const nlohmann::json& parsed) {
        using E = nlohmann::json::parse_event_t;
        switch (event) {
            case E::object_start:
                frames_.push_back({false, 0, {}, {}});
                break;
            case E::array_start:
                frames_.push_back({true, 0, {}, {}});
                break;
            case E::key: {
                Frame& f = frames_.back();
                f.key = parsed.get<std::string>();
                if (!f.keys.insert(f.key).second) throw DuplicateKey{pointer()};
                break;
            }
            case E::object_end:
            case E::array_end:
                frames_.pop_back();
                elementDone();
                break;
            case E::value:
                elementDone();
                break;
        }
    }

  private:
    struct Frame {
        bool array;
        int index;
        std::string key;
        std::set<std::string> keys;
    };
    void elementDone() {
        if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    }
    std::string pointer() const {
        std::string p;
        for (const Frame& f : frames_) p += "/" + (f.array ? std::to_string(f.index) : f.key);
        return p;
    }
    std::vector<Frame> frames_;
};

}  // namespace

Scene loadSceneFile(const std::filesystem::path& path) {
    const std::string label = path.string();
    std::string text;
    try {
        text = readRegularFile(path, kMaxSceneFileBytes, "a scene file");
    } catch (const InputFileError& e) {
        throw UsageError(label + ": cannot read the scene file: " + e.reason());
    }
    Scene scene = parseSceneText(text, label);
    // A mesh, shader or map file named in a scene file is found beside it, wherever phonglab is
    // run from.
    const std::filesystem::path folder = path.parent_path();
    auto besideIt = [&](std::string& file) {
        if (std::filesystem::path(file).is_relative()) {
            file = (folder / file).lexically_normal().string();
        }
    };
    for (Object& o : scene.objects) {
        if (o.mesh.shape == MeshShape::File) besideIt(o.mesh.path);
    }
    if (scene.program) {
        besideIt(scene.program->vertex);
        besideIt(scene.program->fragment);
    }
    for (MaterialSpec& m : scene.materials) {
        for (std::string& map : m.maps) {
            if (isMapFile(map)) besideIt(map);
        }
    }
    return scene;
}

Scene parseSceneText(const std::string& text, const std::string& label) {
    if (text.size() > kMaxSceneFileBytes) {
        throw UsageError(label + ": larger than " + std::to_string(kMaxSceneFileBytes >> 20) +
                         " MiB; a scene file is refused past that");
    }
    bool tooDeep = false;
    nlohmann::json doc;
    try {
        KeyTracker keys;
        doc = nlohmann::json::parse(
            text, [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
                if (depth > kMaxSceneFileDepth) tooDeep = true;
                if (!tooDeep) keys.see(event, parsed);
                return !tooDeep;
            });
    } catch (const DuplicateKey& d) {
        throw UsageError(label + ": " + d.pointer +
                         ": given twice; each key is given once (the second had silently won)");
    } catch (const nlohmann::json::parse_error& e) {
        if (tooDeep) {
            throw UsageError(label + ": nested deeper than " + std::to_string(kMaxSceneFileDepth) +
                             " levels; no scene needs that");
        }
        const auto [line, column] = lineAndColumn(text, e.byte > 0 ? e.byte - 1 : 0);
        throw UsageError(label + ":" + std::to_string(line) + ":" + std::to_string(column) +
                         ": not valid JSON: " + reason(e.what()));
    } catch (const nlohmann::json::out_of_range& e) {
        // A number past double's range (1e400): nlohmann says so with the number's text, not
        // its place; the first occurrence of that text is where it is. (Found by fuzzing.)
        const std::string what = e.what();
        const auto open = what.find('\''), close = what.rfind('\'');
        const std::string number = open != std::string::npos && close > open
                                       ? what.substr(open + 1, close - open - 1)
                                       : "";
        const std::size_t at = number.empty() ? std::string::npos : text.find(number);
        const auto [line, column] = lineAndColumn(text, at == std::string::npos ? 0 : at);
        throw UsageError(label + ":" + std::to_string(line) + ":" + std::to_string(column) +
                         ": the number " + number + " is out of range");
    }
    if (tooDeep) {
        throw UsageError(label + ": nested deeper than " + std::to_string(kMaxSceneFileDepth) +
                         " levels; no scene needs that");
    }
    return sceneFromJson(doc, label);
}

std::string sceneFileText(const std::filesystem::path& path, const Scene& scene) {
    // Mesh, program and map files are written relative to the scene file's folder, so that the two
    // can move together; one on another root stays absolute.
    Scene saved = scene;
    std::error_code ec;
    const std::filesystem::path folder =
        std::filesystem::absolute(path, ec).parent_path().lexically_normal();
    auto relativeToIt = [&](std::string& file) {
        const std::filesystem::path absolute =
            std::filesystem::absolute(file, ec).lexically_normal();
        const std::filesystem::path relative = absolute.lexically_relative(folder);
        file = relative.empty() ? absolute.string() : relative.string();
    };
    for (Object& o : saved.objects) {
        if (o.mesh.shape == MeshShape::File) relativeToIt(o.mesh.path);
    }
    if (saved.program) {
        relativeToIt(saved.program->vertex);
        relativeToIt(saved.program->fragment);
    }
    for (MaterialSpec& m : saved.materials) {
        for (std::string& map : m.maps) {
            if (isMapFile(map)) relativeToIt(map);
        }
    }
    return sceneJsonText(saved);
}

void saveSceneFile(const std::filesystem::path& path, const Scene& scene) {
    const std::string text = sceneFileText(path, scene);
    writeFileAtomically(path,
                        std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

}  // namespace phonglab
