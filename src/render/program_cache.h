// ProgramCache: every GL program the renderer draws with, by what it draws (ProgramKey), each
// entry in one explicit state; built on first use, rebuilt when a file it was assembled from is
// saved (live shaders), keeping its last good build while an edit does not compile.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "gl/shader_program.h"
#include "render/pipeline_key.h"

namespace phonglab {

// The passes of a frame, each with programs of its own.
enum class Pass : std::uint8_t { Object, LightCube, Edges, Lines };

// Which program: its pass, the objects' variant (Pass::Object) and the render path's vertex stage.
struct ProgramKey {
    Pass pass = Pass::Object;
    PipelineKey object;  // Pass::Object only
    bool naive = false;  // Pass::LightCube and Pass::Edges: the naive path's uniforms
    bool srgb = false;   // Pass::LightCube: the cubes' colour sRGB-encoded (ENCODE_SRGB)

    auto fields() const { return std::tie(pass, object, naive, srgb); }
    friend bool operator==(const ProgramKey& a, const ProgramKey& b) {
        return a.fields() == b.fields();
    }
    friend bool operator<(const ProgramKey& a, const ProgramKey& b) {
        return a.fields() < b.fields();
    }
};
static_assert(fieldCount<ProgramKey>() ==
              std::tuple_size_v<decltype(std::declval<ProgramKey>().fields())>);

// Where one entry stands. An entry that does not exist has never been asked for.
enum class ProgramState : std::uint8_t {
    Built,   // its program is the files as they are
    Stale,   // a file it was assembled from changed: built again when next used
    Failed,  // the last build failed (its error kept): the last good program, if any, stays
};

class ProgramCache {
  public:
    // A program and the files it was assembled from (a library's names).
    struct Build {
        gl::ShaderProgram program;
        std::vector<std::string> files;
    };
    using Builder = std::function<Build(const ProgramKey&)>;

    explicit ProgramCache(Builder build) : build_(std::move(build)) {}

    // The key's program, built first if it is new or stale. Throws gl::ShaderCompileError when
    // there is no program to give: a first build that failed (while shaders are live, the
    // entry keeps the error and is not built again until the next reload).
    gl::ShaderProgram& get(const ProgramKey& key);
    // The same, for a program a frame draws with: reload() builds these at once.
    gl::ShaderProgram& use(const ProgramKey& key);

    // Live shaders: every entry assembled from one of `changedFiles` becomes stale (while
    // something failed, every failed one too: any change may be the fix); those used since the
    // last reload are built again now, the rest when next used. Returns how many became stale.
    std::size_t reload(const std::vector<std::string>& changedFiles);

    bool uses(const std::string& file) const;
    // The compiler's messages since the last reload; empty when everything built.
    const std::string& errors() const { return errors_; }
    std::size_t size() const { return entries_.size(); }
    // For tests: an entry's state (nullopt-like Failed/Built/Stale; throws for an unknown key).
    ProgramState state(const ProgramKey& key) const { return entries_.at(key).state; }

  private:
    struct Entry {
        ProgramState state = ProgramState::Built;
        gl::ShaderProgram program;  // the last good build; id 0 when there is none
        std::vector<std::string> files;
        std::string error;  // ProgramState::Failed: the compiler's message
    };
    Builder build_;
    std::map<ProgramKey, Entry> entries_;
    std::vector<ProgramKey> used_;  // since the last reload
    bool forgetUsed_ = false;       // a reload happened: the next use starts the list again
    bool live_ = false;             // a reload happened: shaders are being edited
    std::string errors_;
};

}  // namespace phonglab
