// Lighting maps by source: the built-ins, the page's registered images and files, each chain
// kept once made.
#include "image/map_source.h"

#include <sys/stat.h>

#include <ctime>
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

// A version of a file, told without reading it: its size, its inode, and its last write and
// last status change in nanoseconds. The status change cannot be set back, so an edit that keeps
// the size and restores the time (`cp -p`, `touch -r`) is still a change.
struct FileVersion {
    bool exists = false;  // false: it could not be stat'ed (moved away, mid-save)
    std::uintmax_t size = 0;
    std::uint64_t device = 0, inode = 0;
    std::int64_t writtenNs = 0, changedNs = 0;
    bool operator==(const FileVersion&) const = default;
};

#ifndef __EMSCRIPTEN__
std::int64_t nanoseconds(const timespec& t) {
    return static_cast<std::int64_t>(t.tv_sec) * 1000000000 + t.tv_nsec;
}

std::int64_t nowNs() {
    timespec t{};
    clock_gettime(CLOCK_REALTIME, &t);  // the clock file times are stamped with
    return nanoseconds(t);
}

// A file changed this recently when read may change again within the same time stamp (a
// jiffy on Linux, 2 s on FAT), unseen: it is read once more when this has passed (git's "racy"
// files).
constexpr std::int64_t kRacyNs = 2'000'000'000;
#endif

struct Kept {
    FileVersion version;                    // the file's when read; built-ins: none
    bool racy = false;                      // read within kRacyNs of its change
    std::shared_ptr<const MipChain> chain;  // the last good read
    std::optional<FileVersion> failed;      // the version since read that could not be
    std::string failure;                    // and why
    bool failedRacy = false;                // that read was within kRacyNs of its change
    std::uint64_t lastUse = 0;
};

struct MapStore {
    std::mutex lock;  // the reference's threads and the lab may ask at once
    std::map<std::string, Kept, std::less<>> kept;
    std::map<std::string, std::shared_ptr<const MipChain>, std::less<>> registered;
    std::uint64_t uses = 0;
    // Chains held by nobody else are dropped, the least recently used first, past this.
    std::size_t keepBytes = std::size_t{512} << 20;

    // Drops the least recently used chains nobody else holds (a chain in use costs nothing
    // more kept, and dropping it would read it again each frame) until they fit in keepBytes
    // with `incoming` more, a chain about to be kept and handed out.
    void evict(std::size_t incoming = 0) {
        for (;;) {
            std::size_t loose = incoming;
            auto oldest = kept.end();
            for (auto k = kept.begin(); k != kept.end(); ++k) {
                // One in use, or one whose file is broken now (its last good read is all
                // there is: dropped, the broken file would be decoded, and fail, each frame).
                if (k->second.chain.use_count() != 1 || k->second.failed) continue;
                loose += k->second.chain->bytes();
                if (oldest == kept.end() || k->second.lastUse < oldest->second.lastUse) oldest = k;
            }
            if (loose <= keepBytes || oldest == kept.end()) return;
            kept.erase(oldest);
        }
    }
};

MapStore& store() {
    static MapStore s;
    return s;
}

#ifndef __EMSCRIPTEN__
FileVersion fileVersion(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return {};
    return {true,
            static_cast<std::uintmax_t>(st.st_size),
            static_cast<std::uint64_t>(st.st_dev),
            static_cast<std::uint64_t>(st.st_ino),
            nanoseconds(st.st_mtim),
            nanoseconds(st.st_ctim)};
}
#endif

}  // namespace

std::string mapReadProblem(const std::string& source) {
    MapStore& s = store();
    const std::lock_guard<std::mutex> hold(s.lock);
    const auto k = s.kept.find(source);
    return k == s.kept.end() ? std::string() : k->second.failure;
}

std::size_t keepMapBytes(std::size_t bytes) {
    MapStore& s = store();
    const std::lock_guard<std::mutex> hold(s.lock);
    const std::size_t was = s.keepBytes;
    s.keepBytes = bytes;
    s.evict();
    return was;
}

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
            k->second.lastUse = ++s.uses;
            return k->second.chain;
        }
    }
    // Made or read outside the lock: a large file decoding (a check's thread) does not stall
    // the frames that ask for maps already kept.
    if (source.starts_with(kBuiltinPrefix)) {
        const std::string_view name = std::string_view(source).substr(kBuiltinPrefix.size());
        const std::string_view invert = builtinInversionOf(name);
        std::optional<Image> made = builtinMap(invert.empty() ? name : invert);
        if (!made) {
            throw InputFileError(source, "no such built-in map; a map is " + mapSourceAccepted());
        }
        // An inverted map's levels are its source's inverted, level by level: what a shader
        // inverting the source's filtered texel reads (mip levels of the inverted image round
        // the other way).
        auto chain = invert.empty()
                         ? std::make_shared<const MipChain>(std::move(*made))
                         : std::make_shared<const MipChain>(MipChain(std::move(*made)).inverted());
        const std::lock_guard<std::mutex> hold(s.lock);
        Kept& kept = s.kept.try_emplace(source, Kept{{}, false, chain, std::nullopt, {}, false, 0})
                         .first->second;
        kept.lastUse = ++s.uses;
        return kept.chain;
    }
#ifdef __EMSCRIPTEN__
    throw InputFileError(source, "not a map opened on the page; a map is " + mapSourceAccepted());
#else
    const FileVersion now = fileVersion(source);
    {
        const std::lock_guard<std::mutex> hold(s.lock);
        if (const auto k = s.kept.find(source); k != s.kept.end()) {
            Kept& kept = k->second;
            // A racy read is trusted until the time stamp's tick has surely passed, then read
            // once more.
            const bool trusted = !kept.racy || nowNs() - now.changedNs < kRacyNs;
            if (now.exists && now == kept.version && trusted) {
                kept.lastUse = ++s.uses;
                kept.failed.reset();
                kept.failure.clear();
                return kept.chain;
            }
            // The same broken version as last time: not read again each frame (but once more
            // when that read was racy with the change, as for a good read).
            if (kept.failed && *kept.failed == now &&
                (!kept.failedRacy || nowNs() - now.changedNs < kRacyNs)) {
                kept.lastUse = ++s.uses;
                return kept.chain;
            }
        }
    }
    // Every way the file can be wrong is named by readTextureFile.
    try {
        auto chain = std::make_shared<const MipChain>(readTextureFile(source));
        const std::lock_guard<std::mutex> hold(s.lock);
        s.kept.erase(source);  // its last read is replaced, not kept beside
        s.evict(chain->bytes());
        s.kept[source] = {
            now, nowNs() - now.changedNs < kRacyNs, chain, std::nullopt, {}, false, ++s.uses};
        return chain;
    } catch (const InputFileError& e) {
        // A file read once and unreadable now (mid-save, moved away) is drawn from its last
        // good read, which mapReadProblem says; one never read is refused.
        const std::lock_guard<std::mutex> hold(s.lock);
        const auto k = s.kept.find(source);
        if (k == s.kept.end()) throw;
        k->second.failedRacy = nowNs() - now.changedNs < kRacyNs;
        k->second.failed = now;
        k->second.failure = e.what();
        k->second.lastUse = ++s.uses;
        return k->second.chain;
    }
#endif
}

}  // namespace phonglab
