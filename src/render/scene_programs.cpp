// The renderer's programs: each pass's built from the shader library with its defines, the
// objects' variants compiled ahead, and the live shaders' reloads.
#include <algorithm>
#include <span>
#include <string>

#include "render/scene_renderer.h"
#include "render/shader_constants.h"
#include "scene/lighting_frame.h"

namespace phonglab {

namespace {

void bindBlocks(gl::ShaderProgram& p) {
    p.bindBlock("FrameBlock", std140::kFrameBinding, sizeof(std140::FrameBlock));
}
// The lit objects' programs read the materials too.
void bindObjectBlocks(gl::ShaderProgram& p) {
    bindBlocks(p);
    p.bindBlock("MaterialBlock", std140::kMaterialBinding, sizeof(std140::MaterialBlock));
}

// The uniforms the naive path sets by name (shaders/object.vert and light_cube.vert, NAIVE).
constexpr const char* kNaiveObjectUniforms[] = {"model",         "view",     "projection",
                                                "materialIndex", "tintSign", "useNormalMatrix"};
constexpr const char* kNaiveCubeUniforms[] = {"model", "view", "projection", "color"};
}  // namespace

namespace {
// The files a program was assembled from: every stage's, each once.
std::vector<std::string> filesOf(std::span<const gl::ShaderStage> stages) {
    std::vector<std::string> files;
    for (const gl::ShaderStage& st : stages) {
        for (const std::string& f : st.sourceNames) {
            if (std::find(files.begin(), files.end(), f) == files.end()) files.push_back(f);
        }
    }
    return files;
}
}  // namespace

ProgramCache::Build SceneRenderer::buildProgram(const ProgramKey& key) {
    switch (key.pass) {
        case Pass::Object:
            return buildObjectProgram(key.object);
        case Pass::LightCube:
            return buildLightCubeProgram(key.naive, false, key.srgb);
        case Pass::Edges:
            return buildLightCubeProgram(key.naive, true, false);
        case Pass::Lines:
            return buildLineProgram();
    }
    throw std::logic_error("a pass without programs");
}

ProgramCache::Build SceneRenderer::buildObjectProgram(const PipelineKey& key) {
    std::vector<std::string> defines = commonShaderDefines();
    for (std::string& d : shaderDefines(key)) defines.push_back(std::move(d));
    // Only the custom model's programs read the custom function: a broken --custom file, or a
    // save of it, leaves the chapter's programs alone.
    std::vector<std::string> omit;
    if (key.model != LightingModel::Custom) omit.emplace_back("custom_light.glsl");
    std::vector<gl::ShaderStage> stages;
    stages.push_back(shaders_.stage(GL_VERTEX_SHADER, "object.vert", defines, omit));
    stages.push_back(shaders_.stage(GL_FRAGMENT_SHADER, "object.frag", defines, omit));
    gl::ShaderProgram program = key.naive ? gl::ShaderProgram::buildWithLooseUniforms(
                                                stages, kNaiveObjectUniforms, kMapSamplers)
                                          : gl::ShaderProgram::build(stages, kMapSamplers);
    bindObjectBlocks(program);
    return {std::move(program), filesOf(stages)};
}

ProgramCache::Build SceneRenderer::buildLightCubeProgram(bool naive, bool edges, bool srgb) {
    std::vector<std::string> defines = commonShaderDefines();
    if (naive) defines.emplace_back("NAIVE");
    if (srgb) defines.emplace_back("ENCODE_SRGB");
    if (edges) defines.emplace_back("EDGE_COLOR vec3(0.1, 0.12, 0.25)");
    if (edges && !features_.polygonMode) defines.emplace_back("BARYCENTRIC_EDGES");
    const gl::ShaderStage stages[] = {
        shaders_.stage(GL_VERTEX_SHADER, "light_cube.vert", defines),
        shaders_.stage(GL_FRAGMENT_SHADER, "light_cube.frag", defines)};
    gl::ShaderProgram program =
        naive ? gl::ShaderProgram::buildWithLooseUniforms(stages, kNaiveCubeUniforms)
              : gl::ShaderProgram::build(stages);
    if (!naive) bindBlocks(program);  // the naive one reads its camera from uniforms
    return {std::move(program), filesOf(stages)};
}

ProgramCache::Build SceneRenderer::buildLineProgram() {
    const std::vector<std::string> defines = commonShaderDefines();
    const gl::ShaderStage stages[] = {shaders_.stage(GL_VERTEX_SHADER, "lines.vert", defines),
                                      shaders_.stage(GL_FRAGMENT_SHADER, "lines.frag", defines)};
    gl::ShaderProgram program = gl::ShaderProgram::build(stages);
    bindBlocks(program);
    return {std::move(program), filesOf(stages)};
}

gl::ShaderProgram& SceneRenderer::objectProgram(const PipelineKey& key) {
    return programs_.get({Pass::Object, key, false});
}

gl::ShaderProgram& SceneRenderer::lightCubeProgram(bool edges) {
    return programs_.get(cubeKey(edges, options_.path == RenderPath::Naive));
}

gl::ShaderProgram& SceneRenderer::lineProgram() {
    return programs_.get({Pass::Lines, {}, false});
}

std::size_t SceneRenderer::programCount() const {
    return programs_.size();
}

bool SceneRenderer::usesShaderFile(const std::string& file) const {
    return programs_.uses(file);
}

std::size_t SceneRenderer::reloadShaders(const std::vector<std::string>& changedFiles) {
    return programs_.reload(changedFiles);
}

void SceneRenderer::compileAll(const Scene& scene) {
    // The keys depend on the shading and the lights only: the objects are left out.
    Scene variant = scene;
    variant.objects.resize(1);
    variant.grid = glm::ivec3(1);
    for (std::size_t e = 0; e < kEvaluateNames.size(); ++e) {
        for (std::size_t n = 0; n < kNormalSourceNames.size(); ++n) {
            for (std::size_t s = 0; s < kLightingSpaceNames.size(); ++s) {
                for (std::size_t m = 0; m < kSpecularModelNames.size(); ++m) {
                    variant.shading.evaluate = static_cast<Evaluate>(e);
                    variant.shading.normals = static_cast<NormalSource>(n);
                    variant.shading.space = static_cast<LightingSpace>(s);
                    variant.shading.specular = static_cast<SpecularModel>(m);
                    PipelineKey key =
                        pipelineKey(variant.shading, lightingFrame(variant), std::nullopt);
                    key.naive = options_.path == RenderPath::Naive;
                    objectProgram(key);
                }
            }
        }
    }
    lightCubeProgram();
    lightCubeProgram(true);
    lineProgram();
}

}  // namespace phonglab
