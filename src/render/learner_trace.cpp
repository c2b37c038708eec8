// Building the traced programs and reading their values back, a window of kTraceSlots floats a
// pass (the uniform _plBase says which), as the LEDGER variant's figures are read.
#include "render/learner_trace.h"

#include <cmath>
#include <map>

#include "gl/gl_error.h"
#include "render/offscreen_target.h"

namespace phonglab {

namespace {

// The values of a stage's floats: each site's id, then its components.
StageTrace decode(const std::vector<float>& floats, int count,
                  const std::vector<glsl::Site>& sites) {
    StageTrace t;
    t.truncated = count >= glsl::kTraceLimit;
    std::map<int, int> runs;
    std::size_t i = 0;
    const std::size_t n = std::min<std::size_t>(floats.size(), static_cast<std::size_t>(count));
    while (i < n) {
        const float id = floats[i];
        const int site = static_cast<int>(std::lround(id));
        // Interpolated corners that ran different sites give ids between two.
        if (std::fabs(id - static_cast<float>(site)) > 1e-3f || site < 0 ||
            site >= static_cast<int>(sites.size())) {
            t.problem = "the triangle's corners ran different lines";
            t.values.clear();
            return t;
        }
        const std::size_t k =
            static_cast<std::size_t>(sites[static_cast<std::size_t>(site)].components);
        if (i + 1 + k > n) break;
        TraceValue v;
        v.site = site;
        v.occurrence = runs[site]++;
        v.values.assign(floats.begin() + static_cast<std::ptrdiff_t>(i + 1),
                        floats.begin() + static_cast<std::ptrdiff_t>(i + 1 + k));
        t.values.push_back(std::move(v));
        i += 1 + k;
    }
    return t;
}

}  // namespace

LearnerTrace LearnerTrace::build(const LearnerShaderFiles& files, const std::string& vertexText,
                                 const std::string& fragmentText, bool es) {
    LearnerTrace t;
    t.vertexTree_ = glsl::StageTree::parse(glsl::Stage::Vertex, files.vertex, vertexText);
    t.fragmentTree_ = glsl::StageTree::parse(glsl::Stage::Fragment, files.fragment, fragmentText);
    if (!t.vertexTree_.ok() || !t.fragmentTree_.ok()) {
        t.error_ =
            "glslang does not read your program: " + t.vertexTree_.log() + t.fragmentTree_.log();
        return t;
    }
    const glsl::Dialect dialect = es ? glsl::Dialect::Es300 : glsl::Dialect::Core330;
    t.vertexPrinted_ = glsl::printStage(t.vertexTree_, {dialect, true, false});
    t.fragmentPrinted_ = glsl::printStage(t.fragmentTree_, {dialect, true, false});
    const glsl::PrintedStage passing = glsl::printStage(t.fragmentTree_, {dialect, false, true});
    const glsl::PrintedStage* printed[] = {&t.vertexPrinted_, &t.fragmentPrinted_, &passing};
    for (const glsl::PrintedStage* p : printed) {
        if (!p->ok) {
            t.error_ = "the line-by-line trace cannot yet follow " + p->error;
            return t;
        }
    }
    try {
        t.fragmentProgram_ = LearnerProgram::fromStages(
            files, learnerStage(GL_VERTEX_SHADER, files.vertex, vertexText, es),
            printedLearnerStage(GL_FRAGMENT_SHADER, files.fragment, t.fragmentPrinted_,
                                fragmentText),
            vertexText, fragmentText);
        t.vertexProgram_ = LearnerProgram::fromStages(
            files,
            printedLearnerStage(GL_VERTEX_SHADER, files.vertex, t.vertexPrinted_, vertexText),
            printedLearnerStage(GL_FRAGMENT_SHADER, files.fragment, passing, fragmentText),
            vertexText, fragmentText);
    } catch (const gl::GlError& e) {
        t.error_ = std::string("the traced program does not build: ") + e.what();
    }
    return t;
}

PixelTrace LearnerTrace::at(SceneRenderer& renderer, const Scene& scene, int x, int y,
                            const std::vector<glm::vec3>& corners) const {
    PixelTrace out;
    if (!ok()) return out;
    // The pixel's quad in a 2x2 target (see gpu_ledger.cpp): output 0 the learner's colour,
    // outputs 1 to 7 the trace's window.
    constexpr int kOutputs = 1 + glsl::kTraceVec4s;
    const int wy = scene.height - 1 - y;
    OffscreenTarget target(2, 2, TargetFormat::Rgba32F, kOutputs);
    const ViewportOrigin shifted{-(x & ~1), -(wy & ~1)};
    const int tx = x & 1, ty = 1 - (wy & 1);
    target.bind();
    Scene linear = scene;
    linear.shading.gamma = Gamma::Linear;
    // Only the learner's objects: WebGL refuses a draw whose program (the light cubes') leaves
    // an enabled draw buffer without an output (INVALID_OPERATION), and the probed pixel is an
    // object's, where a light cube is not.
    linear.lightCubes = false;
    auto window = [&](const LearnerProgram& program, int base, std::vector<float>& floats) {
        program.setInt("_plBase", base);
        DrawDescription d = DrawDescription{}.withProgram(program);
        d.origin = shifted;
        d.region = PixelRect{x, y, 1, 1};
        renderer.draw(linear, d);
        gl::checkGlError("drawing the learner's traced program");
        std::vector<float> w;
        for (int k = 1; k < kOutputs; ++k) {
            const glm::vec4 v = target.pixelFloats(k, tx, ty);
            for (int c = 0; c < 4; ++c) w.push_back(v[c]);
        }
        floats.insert(floats.end(), w.begin() + 1, w.end());
        out.color = target.pixelFloats(0, tx, ty);
        return static_cast<int>(std::lround(w[0]));
    };
    auto stage = [&](const LearnerProgram& program, const std::vector<glsl::Site>& sites) {
        std::vector<float> floats;
        const int count = window(program, 0, floats);
        for (int base = glsl::kTraceSlots; base < count; base += glsl::kTraceSlots) {
            window(program, base, floats);
        }
        return std::make_pair(count, decode(floats, count, sites));
    };
    for (const glm::vec3& c : corners) {
        vertexProgram_->setVec3(glsl::kCornerUniform, c);
        vertexProgram_->setInt(glsl::kCornerOnUniform, 1);
        auto [count, corner] = stage(*vertexProgram_, vertexSites());
        // A corner that is not one of the drawn triangle's reads 0 / 0.
        if (count <= 0 || !corner.problem.empty()) {
            corner.values.clear();
            corner.problem = "not a corner of the triangle your program draws at the pixel";
        }
        out.corners.push_back(std::move(corner));
    }
    vertexProgram_->setInt(glsl::kCornerOnUniform, 0);
    auto [vertexCount, vertex] = stage(*vertexProgram_, vertexSites());
    auto [fragmentCount, fragment] = stage(*fragmentProgram_, fragmentSites());
    out.vertex = std::move(vertex);
    out.fragment = std::move(fragment);
    out.drawn = fragmentCount > 0 || vertexCount > 0;
    if (fragmentCount == 0 && vertexCount > 0) out.fragment.problem = "the fragment was discarded";
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return out;
}

}  // namespace phonglab
