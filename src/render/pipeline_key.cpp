// PipelineKey from a frame, and the #defines that specialize the object shaders for it.
#include "render/pipeline_key.h"

#include <stdexcept>

namespace phonglab {

PipelineKey pipelineKey(const Shading& shading, const LightingFrame& f,
                        std::optional<TermOutput> term) {
    if (f.lights.empty() || f.lights.size() > kMaxLights) {
        throw std::invalid_argument("a frame needs 1 to " + std::to_string(kMaxLights) + " lights");
    }
    PipelineKey key;
    key.evaluate = shading.evaluate;
    key.normals = shading.normals;
    key.model = shading.model;
    key.space = f.surfaceSpace;  // the vertex stage's FragPos: view space for mixed-spaces too
    key.rules = f.rules;
    key.view = shading.view;
    key.gamma = shading.gamma;
    key.lightCount = static_cast<std::uint8_t>(f.lights.size());
    for (std::size_t i = 0; i < f.lights.size(); ++i) {
        const LightSource& l = f.lights[i];
        const bool attenuated = hasPosition(l.kind) && l.attenuation != glm::vec3(1.0f, 0.0f, 0.0f);
        key.lights[i] = {l.kind, attenuated, l.termColours};
    }
    key.materialTermColours = f.materialTermColours;
    key.term = term;
    return key;
}

namespace {
std::string listOf(const PipelineKey& key, auto value) {
    std::string s;
    for (std::size_t i = 0; i < key.lightCount; ++i) {
        if (i > 0) s += ", ";
        s += value(key.lights[i]);
    }
    return s;
}
}  // namespace

std::vector<std::string> shaderDefines(const PipelineKey& key) {
    std::vector<std::string> d;
    if (key.space == LightingSpace::View) d.push_back("VIEW_SPACE");
    if (key.evaluate == Evaluate::Vertex) d.push_back("EVALUATE_VERTEX");
    if (key.normals == NormalSource::Face) d.push_back("FACE_NORMALS");
    if (key.model == LightingModel::Custom) d.push_back("CUSTOM_LIGHTING");
    d.push_back(std::string("SPECULAR_BLINN ").append(key.rules.blinn ? "true" : "false"));
    d.push_back(std::string("SPECULAR_GUARD ").append(key.rules.specularGuard ? "true" : "false"));
    d.push_back("MISTAKE " + std::to_string(static_cast<int>(key.rules.mistake)));
    d.push_back("TERM_VIEW " + std::to_string(static_cast<int>(key.view)));
    d.push_back("LIGHT_COUNT " + std::to_string(key.lightCount));
    // The lights' loop written out, F(0) F(1) ...: a GLSL loop is not unrolled by every
    // compiler (a browser's SwiftShader ran the page's frame 3.7x slower with one), and unrolled
    // each light's kind and attenuation are constants its math folds away.
    std::string each = "FOR_EACH_LIGHT(F)";
    for (std::size_t i = 0; i < key.lightCount; ++i) each += " F(" + std::to_string(i) + ")";
    d.push_back(each);
    d.push_back("LIGHT_KINDS " +
                listOf(key, [](LightShape l) { return std::to_string(static_cast<int>(l.kind)); }));
    d.push_back("LIGHT_ATTENUATED " + listOf(key, [](LightShape l) {
                    return std::string(l.attenuated ? "true" : "false");
                }));
    d.push_back("LIGHT_TERM_COLOURS " + listOf(key, [](LightShape l) {
                    return std::string(l.termColours ? "true" : "false");
                }));
    d.push_back(
        std::string("MATERIAL_TERM_COLOURS ").append(key.materialTermColours ? "true" : "false"));
    d.push_back("MAPS " + std::to_string(key.maps));
    // The texture coordinates passed on: for the maps, or the uv view's picture of them.
    d.push_back(
        std::string("TEX_COORDS ").append(key.maps != 0 || key.view == TermView::Uv ? "1" : "0"));
    if (key.ledger) d.push_back("LEDGER");
    if (key.naive) d.push_back("NAIVE");
    if (key.wireframe) d.push_back("WIREFRAME");
    if (key.gamma == Gamma::Srgb) d.push_back("ENCODE_SRGB");
    if (key.term) {
        d.push_back("TERM_OUTPUT " + std::to_string(static_cast<int>(key.term->term)));
        d.push_back("TERM_LIGHT " + std::to_string(key.term->light));
    }
    return d;
}

}  // namespace phonglab
