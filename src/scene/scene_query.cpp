// URL queries to scenes and back, through the command line's flag tables.
#include "scene/scene_query.h"

#include <algorithm>
#include <cctype>

#include "scene/scene_flags.h"
#include "scene/usage_error.h"
#include "util/suggest.h"

namespace phonglab {

namespace {
int hexDigit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

const SceneFlagInfo* flagNamed(const std::string& flag) {
    for (const SceneFlagInfo& f : sceneFlags()) {
        if (f.flag == flag) return &f;
    }
    return nullptr;
}

std::vector<std::string> parameterNames() {
    std::vector<std::string> names;
    for (const SceneFlagInfo& f : sceneFlags()) names.push_back(f.flag.substr(2));
    return names;
}
}  // namespace

std::string percentDecode(std::string_view text) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '+') {
            out += ' ';
        } else if (c == '%' && i + 2 < text.size() && hexDigit(text[i + 1]) >= 0 &&
                   hexDigit(text[i + 2]) >= 0) {
            out += static_cast<char>(hexDigit(text[i + 1]) * 16 + hexDigit(text[i + 2]));
            i += 2;
        } else {
            out += c;
        }
    }
    return out;
}

std::string percentEncode(std::string_view text) {
    static const char* hex = "0123456789ABCDEF";
    std::string out;
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (std::isalnum(u) != 0 || std::string_view("-_.~,:").find(c) != std::string_view::npos) {
            out += c;
        } else {
            out += '%';
            out += hex[u >> 4];
            out += hex[u & 15];
        }
    }
    return out;
}

QueryScene sceneFromQuery(std::string_view query, std::span<const std::string_view> pageKeys) {
    QueryScene out;
    if (!query.empty() && query.front() == '?') query.remove_prefix(1);
    // Each parameter alone first: its name and its value, against the default scene.
    std::vector<std::pair<std::string, std::string>> accepted;  // (flag, value)
    std::size_t start = 0;
    while (start <= query.size()) {
        std::size_t end = query.find('&', start);
        if (end == std::string_view::npos) end = query.size();
        const std::string_view item = query.substr(start, end - start);
        start = end + 1;
        if (item.empty()) continue;
        const std::size_t eq = item.find('=');
        const std::string name = percentDecode(item.substr(0, eq));
        const std::string value =
            eq == std::string_view::npos ? std::string() : percentDecode(item.substr(eq + 1));
        if (std::find(pageKeys.begin(), pageKeys.end(), name) != pageKeys.end()) {
            out.page.emplace_back(name, value);
            continue;
        }
        const SceneFlagInfo* info = flagNamed("--" + name);
        if (info == nullptr || name.rfind("-", 0) == 0) {
            std::string msg = "no such parameter";
            if (const auto near = nearest(name, parameterNames())) {
                msg += " (did you mean " + *near + "?)";
            }
            out.errors.push_back({name, msg});
            continue;
        }
        if (info->shape.empty() && !value.empty()) {
            out.errors.push_back({name, "takes no value: write \"" + name + "\" alone"});
            continue;
        }
        if (!info->shape.empty() && eq == std::string_view::npos) {
            out.errors.push_back(
                {name, "needs a value: " + name + "=" + info->shape + " (" + info->help + ")"});
            continue;
        }
        try {
            (void)applyFlagValues(Scene{}, {{info->flag, {value}}});
        } catch (const UsageError& e) {
            out.errors.push_back({name, e.what()});
            continue;
        }
        accepted.emplace_back(info->flag, value);
    }
    // Then together; if they break the scene as a whole (a camera on its target), each is added
    // in turn and what breaks the scene with the ones before it is left out.
    GivenFlags all;
    for (const auto& [flag, value] : accepted) all[flag].push_back(value);
    try {
        out.scene = applyFlags(Scene{}, all);
        return out;
    } catch (const UsageError&) {
    }
    GivenFlags flags;
    for (const auto& [flag, value] : accepted) {
        GivenFlags trial = flags;
        trial[flag].push_back(value);
        try {
            out.scene = applyFlags(Scene{}, trial);
            flags = std::move(trial);
        } catch (const UsageError& e) {
            out.errors.push_back({flag.substr(2), e.what()});
        }
    }
    return out;
}

std::string queryFor(const Scene& scene) {
    const auto flags = flagsFor(scene);
    if (!flags) return {};
    std::string q;
    for (std::size_t i = 0; i + 1 < flags->size(); i += 2) {
        if (!q.empty()) q += '&';
        q += (*flags)[i].substr(2) + "=" + percentEncode((*flags)[i + 1]);
    }
    return q;
}

}  // namespace phonglab
