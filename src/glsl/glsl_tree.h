// The learner's GLSL as Khronos glslang parses it: each stage's assignments with their lines
// and the variables they set, the start of the line-by-line analysis of the learner's code.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace phonglab::glsl {

enum class Stage { Vertex, Fragment };

// One assignment of the program (an initializer, `=`, or `+=` and its kin), as glslang's tree
// has it: the implicit conversions resolved, its place the learner's line and column.
struct Assignment {
    int line = 0;    // 1-based, in the stage's file
    int column = 0;  // 1-based
    // What it sets: "lightDir", "material.diffuse", "pointLights[2].position", "FragColor",
    // "color.rgb" (a swizzle), "a[i]" (an index that is not a constant).
    std::string target;
    std::string type;      // the value's GLSL type: "vec3", "float", "mat3", "Light"
    std::string function;  // the function it is in: "main", "calcLight"
    std::string op;        // "=", "+=", "-=", "*=", "/="
};

struct ParsedStage {
    bool ok = false;
    // glslang's messages as it gives them ("ERROR: NAME:LINE: ..."), empty when none.
    std::string log;
    // In the order of the source, function by function (a call's body is listed once, where
    // its function is defined).
    std::vector<Assignment> assignments;
};

// One stage parsed by glslang and kept (the printer walks it again): move-only.
class StageTree {
  public:
    // Parses `text` (GLSL 330 core, as the chapters write it; its #version decides) as `stage`;
    // `name` names it in the messages.
    static StageTree parse(Stage stage, std::string_view name, const std::string& text);
    StageTree();
    ~StageTree();
    StageTree(StageTree&&) noexcept;
    StageTree& operator=(StageTree&&) noexcept;

    bool ok() const { return ok_; }
    const std::string& log() const { return log_; }
    Stage stage() const { return stage_; }
    const std::string& text() const { return text_; }
    // The learner's line `n` (1-based), without its newline; empty past the end.
    std::string lineText(int n) const;

    struct Parsed;  // glslang's objects (stage_tree.h)
    const Parsed& parsed() const { return *parsed_; }

  private:
    std::unique_ptr<Parsed> parsed_;
    bool ok_ = false;
    std::string log_;
    Stage stage_ = Stage::Vertex;
    std::string text_;
};

// Parses `text` (GLSL 330 core, as the chapters write it; its #version decides) as `stage`;
// `name` names it in the messages.
ParsedStage parseStage(Stage stage, std::string_view name, const std::string& text);

}  // namespace phonglab::glsl
