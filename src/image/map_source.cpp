// Lighting maps by source: the built-ins, the page's registered images and files, each chain
// kept once made.
#include "image/map_source.h"

#include <filesystem>
#include <map>
#include <mutex>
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
    for (const BuiltinMap& b : kBuiltinMaps)
        out += std::string(kBuiltinPrefix) + std::string(b.name) + ", ";
    return out + "or a PNG or JPEG file (8-bit or 16-bit, grey, RGB or RGBA; taken as linear)";
}

bool isMapSource(std::string_view text) {
    if (text.empty() || text == "none") return false;
    if (!text.starts_with(kBuiltinPrefix)) return true;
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
    const std::lock_guard<std::mutex> hold(s.lock);
    if (const auto r = s.registered.find(source); r != s.registered.end()) return r->second;
    if (source.starts_with(kBuiltinPrefix)) {
        if (const auto k = s.kept.find(source); k != s.kept.end()) return k->second.chain;
        std::optional<Image> made =
            builtinMap(std::string_view(source).substr(kBuiltinPrefix.size()));
        if (!made)
            throw InputFileError(source, "no such built-in map; a map is " + mapSourceAccepted());
        auto chain = std::make_shared<const MipChain>(std::move(*made));
        s.kept[source] = {0, {}, chain};
        return chain;
    }
#ifdef __EMSCRIPTEN__
    throw InputFileError(source, "the page reads the built-in maps and the files opened in it");
#else
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(source, ec);
    const std::filesystem::file_time_type written =
        ec ? std::filesystem::file_time_type{} : std::filesystem::last_write_time(source, ec);
    if (!ec) {
        if (const auto k = s.kept.find(source);
            k != s.kept.end() && k->second.size == size && k->second.written == written) {
            return k->second.chain;
        }
    }
    // Read (and every way it can be wrong named) outside the cache's bookkeeping: a file that
    // fails is not kept.
    auto chain = std::make_shared<const MipChain>(readTextureFile(source));
    if (!ec) s.kept[source] = {size, written, chain};
    return chain;
#endif
}

}  // namespace phonglab
