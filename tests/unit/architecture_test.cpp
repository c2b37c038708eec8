// docs/ARCHITECTURE.md's layers are the code's: every folder of src/ is named in its Layers block
// once, and no file of src/ includes a folder that block puts above the file's own.
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace phonglab {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = PHONGLAB_SOURCE_DIR;

std::string fileText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The Layers block's folders, top first: the lines of its code block that start with "src/".
std::vector<std::string> statedLayers() {
    const std::string doc = fileText(kRoot / "docs/ARCHITECTURE.md");
    const std::size_t section = doc.find("\n## Layers\n");
    if (section == std::string::npos) return {};
    const std::size_t open = doc.find("\n```\n", section);
    const std::size_t close = doc.find("\n```\n", open + 1);
    std::istringstream block(doc.substr(open + 5, close - open - 5));
    std::vector<std::string> layers;
    static const std::regex row(R"(^src/([a-z_]+)\s)");
    for (std::string line; std::getline(block, line);) {
        std::smatch m;
        if (std::regex_search(line, m, row)) layers.push_back(m[1]);
    }
    return layers;
}

std::set<std::string> sourceFolders() {
    std::set<std::string> out;
    for (const auto& e : fs::directory_iterator(kRoot / "src")) {
        if (e.is_directory()) out.insert(e.path().filename().string());
    }
    return out;
}

TEST(Architecture, EverySourceFolderIsALayerNamedOnce) {
    const std::vector<std::string> layers = statedLayers();
    ASSERT_GE(layers.size(), 10u) << "docs/ARCHITECTURE.md has no Layers block of src/ folders";
    std::map<std::string, int> count;
    for (const std::string& l : layers) ++count[l];
    for (const auto& [layer, n] : count) {
        EXPECT_EQ(n, 1) << "src/" << layer << " is named " << n << " times";
        EXPECT_TRUE(fs::is_directory(kRoot / "src" / layer))
            << "src/" << layer << " is named but is no folder";
    }
    for (const std::string& folder : sourceFolders()) {
        EXPECT_EQ(count.count(folder), 1u)
            << "src/" << folder << " is not named in docs/ARCHITECTURE.md's Layers";
    }
}

TEST(Architecture, NoFileIncludesALayerAboveItsOwn) {
    const std::vector<std::string> layers = statedLayers();
    ASSERT_FALSE(layers.empty());
    std::map<std::string, std::size_t> depth;  // 0: the top
    for (std::size_t i = 0; i < layers.size(); ++i) depth[layers[i]] = i;
    static const std::regex include(R"(^\s*#\s*include\s+"([a-z_]+)/)");
    int files = 0, includes = 0;
    for (const auto& e : fs::recursive_directory_iterator(kRoot / "src")) {
        const fs::path& p = e.path();
        if (!e.is_regular_file() || (p.extension() != ".h" && p.extension() != ".cpp")) continue;
        const std::string own = fs::relative(p, kRoot / "src").begin()->string();
        if (!depth.count(own)) continue;  // named by the test above
        ++files;
        std::istringstream text(fileText(p));
        int lineNo = 0;
        for (std::string line; std::getline(text, line);) {
            ++lineNo;
            std::smatch m;
            if (!std::regex_search(line, m, include)) continue;
            const std::string target = m[1];
            if (!depth.count(target)) continue;  // not a folder of src/ (a test's, a library's)
            ++includes;
            EXPECT_GE(depth[target], depth[own])
                << fs::relative(p, kRoot).string() << ":" << lineNo << " includes " << target
                << "/, a layer above src/" << own << " in docs/ARCHITECTURE.md";
        }
    }
    // The scan saw the tree: a wrong root would pass on nothing.
    EXPECT_GT(files, 200);
    EXPECT_GT(includes, 500);
}

// Calls found(file, line number, match) for each line of the files in src/`folder` that `re`
// matches; returns how many files it read.
template <typename Found>
int eachMatchingLine(const std::string& folder, const std::regex& re, Found found) {
    int files = 0;
    for (const auto& e : fs::directory_iterator(kRoot / "src" / folder)) {
        if (!e.is_regular_file()) continue;
        ++files;
        std::istringstream text(fileText(e.path()));
        int lineNo = 0;
        for (std::string line; std::getline(text, line);) {
            ++lineNo;
            std::smatch m;
            if (std::regex_search(line, m, re)) {
                found("src/" + folder + "/" + e.path().filename().string(), lineNo, m);
            }
        }
    }
    return files;
}

// The window (src/app) and the page (src/web) are two faces of one lab model (src/lab): neither
// includes the other, whatever their order in the block.
TEST(Architecture, TheWindowAndThePageIncludeNothingOfEachOther) {
    static const std::regex include(R"(^\s*#\s*include\s+"(app|web)/)");
    int files = 0;
    for (const std::string face : {"app", "web"}) {
        files += eachMatchingLine(
            face, include, [&](const std::string& file, int line, const std::smatch& m) {
                if (m[1] != face) {
                    ADD_FAILURE() << file << ":" << line << " includes " << m[1] << "/";
                }
            });
    }
    EXPECT_GT(files, 5);
}

// The lab model both faces share holds no GL: no file of src/lab includes the GL, the renderer or
// the platform (the faces hand it their GL ledger, lab_controller.h's inspectPoint).
TEST(Architecture, TheLabModelIncludesNoGl) {
    static const std::regex include(
        R"(^\s*#\s*include\s+["<](gl|render|platform|epoxy|GLFW|imgui)[/._])");
    const int files = eachMatchingLine("lab", include,
                                       [](const std::string& file, int line, const std::smatch& m) {
                                           ADD_FAILURE() << file << ":" << line << ": " << m.str();
                                       });
    EXPECT_GT(files, 8);
}

}  // namespace
}  // namespace phonglab
