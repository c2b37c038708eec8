// Shader lookup and variant assembly.
#include "render/shader_library.h"

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "render/embedded_shaders.h"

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
        return ShaderLibrary(std::filesystem::path(dir));
    }
    return ShaderLibrary();
}

std::string ShaderLibrary::text(const std::string& name) const {
    if (folder_) {
        const auto path = *folder_ / name;
        std::ifstream in(path);
        if (in) {
            std::ostringstream s;
            s << in.rdbuf();
            return s.str();
        }
        if (std::filesystem::exists(path)) throw std::runtime_error("cannot read " + path.string());
    }
    for (const EmbeddedShader& s : embeddedShaders()) {
        if (s.name == name) return std::string(s.text);
    }
    throw std::runtime_error("no shader named " + name);
}

gl::ShaderStage ShaderLibrary::stage(GLenum type, const std::string& file,
                                     const std::vector<std::string>& defines) const {
    static const std::regex include(R"(^\s*#\s*include\s+"([^"]+)\"\s*(//.*)?$)");
    gl::ShaderStage out{type, {}, {file}};
    const std::vector<std::string> lines = splitLines(text(file));
    if (lines.empty() || lines[0].rfind("#version", 0) != 0) {
        throw std::runtime_error(file + ":1: a shader must start with its #version line");
    }
    std::ostringstream s;
    s << lines[0] << '\n';
    for (const std::string& d : defines) s << "#define " << d << '\n';
    // GLSL 3.30's `#line L S`: the line after the directive is line L of source string S.
    s << "#line 2 0\n";
    for (std::size_t i = 1; i < lines.size(); ++i) {
        std::smatch m;
        if (!std::regex_match(lines[i], m, include)) {
            s << lines[i] << '\n';
            continue;
        }
        const std::string included = m[1];
        const int index = static_cast<int>(out.sourceNames.size());
        out.sourceNames.push_back(included);
        s << "#line 1 " << index << '\n' << text(included);
        s << "\n#line " << (i + 2) << " 0\n";
    }
    out.text = s.str();
    return out;
}

}  // namespace phonglab
