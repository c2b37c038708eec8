// Lighting maps by source: the built-ins, the page's registered images and files, each chain
// kept once made.
#include "image/map_source.h"

#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <tuple>

#include "image/builtin_maps.h"
#ifndef __EMSCRIPTEN__
#include "image/texture_file.h"
#endif
#include "util/regular_file.h"

namespace phonglab {

namespace {

struct Kept {
    // A file's size and last write, when read: a change reads it again.
    std::uintmax_t size = 0;
    std::filesystem::file_time_type written{};
    std::shared_ptr<const MipChain> chain;
};

struct MapStore {
    std::mutex lock;  // the reference's threads and the lab may ask at once
    std::map<std::string, Kept, std::less<>> kept;
    std::map<std::string, std::shared_ptr<const MipChain>, std::less<>> registered;
};

MapStore& store() {
    static MapStore s;
    return s;
}

}  // namespace

std::string mapSourceAccepted() {
    std::string out = "none, ";
    for (const BuiltinMap& b : kBuiltinMaps) {
        out += std::string(kBuiltinPrefix) + std::string(b.name) + ", ";
    }
#ifdef __EMSCRIPTEN__
    return out + "or the name of an image opened with the row's file button";
#else
    return out + "or a PNG or JPEG file (8-bit or 16-bit, grey, RGB or RGBA; taken as linear)";
#endif
}

bool isMapSource(std::string_view text) {
    if (text.empty() || text == "none") return false;
#ifdef __EMSCRIPTEN__
    // The page reads no files: a map is a built-in or one opened on the page (registerMap).
    if (!text.starts_with(kBuiltinPrefix)) {
        MapStore& s = store();
        const std::lock_guard<std::mutex> hold(s.lock);
        return s.registered.contains(text);
    }
#else
    if (!text.starts_with(kBuiltinPrefix)) return true;
#endif
    const std::string_view name = text.substr(kBuiltinPrefix.size());
    for (const BuiltinMap& b : kBuiltinMaps) {
        if (b.name == name) return true;
    }
    return false;
}

void registerMap(const std::string& name, Image image) {
    MapStore& s = store();
    auto chain = std::make_shared<const MipChain>(std::move(image));
    const std::lock_guard<std::mutex> hold(s.lock);
    s.registered[name] = std::move(chain);
}

std::shared_ptr<const MipChain> loadMap(const std::string& source) {
    MapStore& s = store();
    {
        const std::lock_guard<std::mutex> hold(s.lock);
        if (const auto r = s.registered.find(source); r != s.registered.end()) return r->second;
        if (const auto k = s.kept.find(source);
            source.starts_with(kBuiltinPrefix) && k != s.kept.end()) {
            return k->second.chain;
        }
    }
    // Made or read outside the lock: a large file decoding (a check's thread) does not stall
    // the frames that ask for maps already kept.
    if (source.starts_with(kBuiltinPrefix)) {
        std::optional<Image> made =
            builtinMap(std::string_view(source).substr(kBuiltinPrefix.size()));
        if (!made) {
            throw InputFileError(source, "no such built-in map; a map is " + mapSourceAccepted());
        }
        auto chain = std::make_shared<const MipChain>(std::move(*made));
        const std::lock_guard<std::mutex> hold(s.lock);
        return s.kept.try_emplace(source, Kept{0, {}, chain}).first->second.chain;
    }
#ifdef __EMSCRIPTEN__
    throw InputFileError(source, "not a map opened on the page; a map is " + mapSourceAccepted());
#else
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(source, ec);
    const std::filesystem::file_time_type written =
        ec ? std::filesystem::file_time_type{} : std::filesystem::last_write_time(source, ec);
    if (!ec) {
        const std::lock_guard<std::mutex> hold(s.lock);
        if (const auto k = s.kept.find(source);
            k != s.kept.end() && k->second.size == size && k->second.written == written) {
            return k->second.chain;
        }
    }
    // Every way the file can be wrong is named by readTextureFile; a file that fails is not
    // kept (an edit that mends it is read again).
    auto chain = std::make_shared<const MipChain>(readTextureFile(source));
    if (!ec) {
        const std::lock_guard<std::mutex> hold(s.lock);
        s.kept[source] = {size, written, chain};
    }
    return chain;
#endif
}

}  // namespace phonglab
