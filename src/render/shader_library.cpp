// Shader lookup and variant assembly.
#include "render/shader_library.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include "render/embedded_shaders.h"
#include "util/regular_file.h"

namespace phonglab {

namespace {
std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}
}  // namespace

ShaderLibrary ShaderLibrary::fromEnvironment() {
    if (const char* dir = std::getenv("PHONGLAB_SHADER_DIR"); dir != nullptr && *dir != '\0') {
        // A folder that is not there, or holds nothing, is a mistake to say, not a reason to
        // fall back to the built-in shaders silently.
        const std::filesystem::path folder(dir);
        std::error_code ec;
        if (!std::filesystem::is_directory(folder, ec)) {
            throw std::runtime_error("PHONGLAB_SHADER_DIR=" + folder.string() +
                                     ": no such folder (it must hold the shaders to use instead "
                                     "of the built-in ones)");
        }
        if (std::filesystem::is_empty(folder, ec)) {
            throw std::runtime_error("PHONGLAB_SHADER_DIR=" + folder.string() +
                                     ": the folder is empty (it must hold the shaders to use "
                                     "instead of the built-in ones)");
        }
        return ShaderLibrary(folder);
    }
    return ShaderLibrary();
}

namespace {
// A shader file from disk: a regular file, at most kMaxShaderFileBytes, with no NUL byte (the
// driver stops reading at one, and its error then fell on the file that included this one).
std::string readShaderFile(const std::filesystem::path& path) {
    std::string text = readRegularFile(path, kMaxShaderFileBytes, "a shader file");
    if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
        const auto line =
            1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n');
        throw std::runtime_error(path.string() + ":" + std::to_string(line) +
                                 ": a NUL byte; a shader file is text, and GLSL ends at one");
    }
    return text;
}
}  // namespace

void ShaderLibrary::setFile(const std::string& name, const std::filesystem::path& path) {
    (void)readShaderFile(path);  // a FIFO, a folder, a NUL byte: refused now, with the reason
    files_[name] = path;
}

namespace {
// A path as one spelling: absolute, `.` and `..` resolved, symlinks followed where it exists, no
// trailing separator; so that "dir/", "./dir" and "/home/me/dir" compare equal.
std::filesystem::path canonicalForm(const std::filesystem::path& p) {
    std::error_code ec;
    std::filesystem::path c = std::filesystem::weakly_canonical(std::filesystem::absolute(p), ec);
    if (ec) c = std::filesystem::absolute(p).lexically_normal();
    if (c.has_relative_path() && c.filename().empty()) c = c.parent_path();
    return c;
}
}  // namespace

std::optional<std::string> ShaderLibrary::nameOf(const std::filesystem::path& path) const {
    const auto file = canonicalForm(path);
    for (const auto& [name, p] : files_) {
        if (canonicalForm(p) == file) return p.string();
    }
    if (folder_ && file.parent_path() == canonicalForm(*folder_)) {
        const std::string name = file.filename().string();
        // A file of the folder that setFile replaced is not the one in use.
        if (files_.count(name) == 0) return name;
    }
    return std::nullopt;
}

std::string ShaderLibrary::text(const std::string& name) const {
    // A file the user gave by path (--custom), or one of the shader folder: a regular file of
    // at most kMaxShaderFileBytes (a FIFO there had blocked the lab forever, /dev/zero filled
    // the memory).
    if (const auto f = files_.find(name); f != files_.end()) {
        return readShaderFile(f->second);
    }
    if (folder_) {
        const auto path = *folder_ / name;
        std::error_code ec;
        // A name the folder does not have is the built-in file's; one it has (even a FIFO or a
        // dangling link) is the folder's, and must be readable.
        if (std::filesystem::exists(std::filesystem::symlink_status(path, ec))) {
            return readShaderFile(path);
        }
    }
    for (const EmbeddedShader& s : embeddedShaders()) {
        if (s.name == name) return std::string(s.text);
    }
    throw std::runtime_error("no shader named " + name);
}

namespace {
constexpr std::size_t kMaxIncludeDepth = 64;

struct Assembly {
    std::ostringstream text;
    gl::ShaderStage* stage;
    std::vector<std::string> chain;  // the files being included, outermost first
    std::vector<std::string> done;   // the files included already: each once only
    const std::vector<std::string>* omit;
};
}  // namespace

void ShaderLibrary::append(const std::string& file, void* assemblyPtr) const {
    static const std::regex include(R"(^\s*#\s*include\s+"([^"]+)\"\s*(//.*)?$)");
    Assembly& a = *static_cast<Assembly*>(assemblyPtr);
    const int source = static_cast<int>(a.stage->sourceNames.size());
    // A file given by path is named by it, in messages and for the watcher (nameOf).
    const auto given = files_.find(file);
    a.stage->sourceNames.push_back(given != files_.end() ? given->second.string() : file);
    a.chain.push_back(file);
    const std::vector<std::string> lines = splitLines(text(file));
    for (std::size_t i = a.chain.size() == 1 ? 1 : 0; i < lines.size(); ++i) {
        const int lineNumber = static_cast<int>(i) + 1;
        std::smatch m;
        if (!std::regex_match(lines[i], m, include)) {
            a.text << lines[i] << '\n';
            a.stage->origins.push_back({source, lineNumber});
            continue;
        }
        const std::string included = m[1];
        const std::string here = file + ":" + std::to_string(lineNumber) + ": ";
        // An include names a file of the shader folder (or a built-in one): a path out of it
        // ("../../etc/passwd", "/dev/zero") had been read and its first line echoed.
        const std::filesystem::path includedPath(included);
        const bool leaves =
            includedPath.is_absolute() ||
            std::any_of(includedPath.begin(), includedPath.end(),
                        [](const std::filesystem::path& part) { return part == ".."; });
        if (leaves) {
            throw std::runtime_error(here + "#include \"" + included +
                                     "\": an include names a file of the shader folder, without "
                                     "\"..\" or a leading \"/\"");
        }
        if (std::find(a.chain.begin(), a.chain.end(), included) != a.chain.end()) {
            std::string cycle;
            for (const std::string& f : a.chain) cycle += f + " -> ";
            throw std::runtime_error(here + "#include cycle: " + cycle + included);
        }
        if (std::find(a.done.begin(), a.done.end(), included) != a.done.end()) continue;
        if (std::find(a.omit->begin(), a.omit->end(), included) != a.omit->end()) continue;
        // Each level is a call: a chain of 20,000 files overflowed the stack (exit 139). No
        // real shader nests deeper than a handful.
        if (a.chain.size() >= kMaxIncludeDepth) {
            throw std::runtime_error(
                here + "#include \"" + included + "\": includes nested more than " +
                std::to_string(kMaxIncludeDepth) + " deep (from " + a.chain.front() + ")");
        }
        try {
            (void)text(included);
        } catch (const std::exception& e) {
            // A file the user gave by path (--custom) is named by its own message; where it
            // is included from is phonglab's business.
            if (files_.count(included) != 0) throw;
            throw std::runtime_error(here + "#include \"" + included + "\": " + e.what());
        }
        append(included, assemblyPtr);
    }
    a.chain.pop_back();
    a.done.push_back(file);
}

gl::ShaderStage ShaderLibrary::stage(GLenum type, const std::string& file,
                                     const std::vector<std::string>& defines,
                                     const std::vector<std::string>& omit) const {
    gl::ShaderStage out{type, {}, {}, {}, {}};
    const std::vector<std::string> lines = splitLines(text(file));
    if (lines.empty() || lines[0].rfind("#version", 0) != 0) {
        throw std::runtime_error(file + ":1: a shader must start with its #version line");
    }
    Assembly a;
    a.stage = &out;
    a.omit = &omit;
    // The #version line, then the variant's defines (counted as the #version line's), then the
    // rest of the file with every #include replaced by the file, once each.
    // GLSL ES 3.00 is GLSL 3.30 without what phonglab's shaders do not use (geometry stages,
    // interface blocks between stages), and with precision: the same files serve both.
    a.text << (es_ ? "#version 300 es" : lines[0]) << '\n';
    out.origins.push_back({0, 1});
    if (es_) {
        for (const char* p : {"precision highp float;", "precision highp int;"}) {
            a.text << p << '\n';
            out.origins.push_back({0, 1});
        }
    }
    for (const std::string& d : defines) {
        a.text << "#define " << d << '\n';
        out.origins.push_back({0, 1});
    }
    append(file, &a);
    out.text = a.text.str();
    return out;
}

}  // namespace phonglab
