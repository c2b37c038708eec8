// Drawing the chapter's scene: the lit cube, then the light cube sharing its VBO.
#include "render/scene_renderer.h"

#include <cstdint>
#include <string>

#include "geometry/cube.h"
#include "geometry/sphere.h"
#include "gl/gl_error.h"
#include "scene/lighting_frame.h"

namespace phonglab {

namespace {
constexpr GLsizei kStride = sizeof(Vertex);  // 6 floats: position, normal
constexpr GLsizei kCubeVertexCount = 36;

void setPhong(gl::ShaderProgram& p, const PhongParams& phong) {
    p.set("phong.ambientStrength", phong.ambientStrength);
    p.set("phong.diffuseStrength", phong.diffuseStrength);
    p.set("phong.specularStrength", phong.specularStrength);
    p.set("phong.shininess", phong.shininess);
    p.set("phong.specularGuard", phong.specularGuard ? 1 : 0);
}
}  // namespace

SceneRenderer::SceneRenderer(ShaderLibrary shaders, RendererOptions options)
    : shaders_(std::move(shaders)),
      options_(options),
      vbo_(gl::makeBuffer()),
      objectVao_(gl::makeVertexArray()),
      lightVao_(gl::makeVertexArray()) {
    const auto cube = options.useSeedWinding ? seedCubeVertices() : cubeVertices();
    vertices_.assign(cube.begin(), cube.end());
    sphereFirst_ = static_cast<GLint>(vertices_.size());
    const auto sphere = sphereVertices();
    vertices_.insert(vertices_.end(), sphere.begin(), sphere.end());
    sphereCount_ = static_cast<GLsizei>(sphere.size());

    glBindBuffer(GL_ARRAY_BUFFER, vbo_.id());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices_.size() * sizeof(Vertex)),
                 vertices_.data(), GL_STATIC_DRAW);

    glBindVertexArray(objectVao_.id());
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kStride, nullptr);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, kStride,
                          reinterpret_cast<void*>(offsetof(Vertex, normal)));
    glEnableVertexAttribArray(1);

    // The chapter's trick: the light cube reuses the object's vertex data, positions only,
    // by keeping the stride of 6 floats and skipping the normals.
    glBindVertexArray(lightVao_.id());
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kStride, nullptr);
    glEnableVertexAttribArray(0);

    glBindVertexArray(0);
    gl::checkGlError("uploading the cube");
}

gl::ShaderProgram& SceneRenderer::objectProgram(ShadingModel shading, LightingSpace space) {
    const auto key = std::make_pair(shading, space);
    if (auto it = objectPrograms_.find(key); it != objectPrograms_.end()) return it->second;

    std::vector<std::string> defines;
    if (space == LightingSpace::View) defines.push_back("VIEW_SPACE");
    if (shading == ShadingModel::Gouraud) defines.push_back("GOURAUD");
    defines.push_back(shading == ShadingModel::Blinn ? "USE_BLINN true" : "USE_BLINN false");

    std::vector<gl::ShaderStage> stages;
    stages.push_back(shaders_.stage(GL_VERTEX_SHADER, "object.vert", defines));
    if (shading == ShadingModel::Flat) {
        stages.push_back(shaders_.stage(GL_GEOMETRY_SHADER, "object_flat.geom", defines));
    }
    stages.push_back(shaders_.stage(GL_FRAGMENT_SHADER, "object.frag", defines));
    return objectPrograms_.emplace(key, gl::ShaderProgram::build(stages)).first->second;
}

gl::ShaderProgram& SceneRenderer::lightCubeProgram() {
    if (!lightCubeBuilt_) {
        const gl::ShaderStage stages[] = {
            shaders_.stage(GL_VERTEX_SHADER, "light_cube.vert", {}),
            shaders_.stage(GL_FRAGMENT_SHADER, "light_cube.frag", {})};
        lightCubeProgram_ = gl::ShaderProgram::build(stages);
        lightCubeBuilt_ = true;
    }
    return lightCubeProgram_;
}

void SceneRenderer::compileAll() {
    for (std::size_t m = 0; m < kShadingModelNames.size(); ++m) {
        for (std::size_t s = 0; s < kLightingSpaceNames.size(); ++s) {
            objectProgram(static_cast<ShadingModel>(m), static_cast<LightingSpace>(s));
        }
    }
    lightCubeProgram();
}

void SceneRenderer::draw(const Scene& scene) {
    const LightingFrame f = lightingFrame(scene);

    glViewport(0, 0, scene.width, scene.height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    if (options_.cullBackFaces) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        glFrontFace(GL_CCW);
    } else {
        glDisable(GL_CULL_FACE);
    }
    glPolygonMode(GL_FRONT_AND_BACK, options_.wireframe ? GL_LINE : GL_FILL);
    glClearColor(scene.background.x, scene.background.y, scene.background.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    gl::ShaderProgram& object = objectProgram(scene.shading, scene.space);
    object.use();
    object.set("model", f.model);
    object.set("view", f.view);
    object.set("projection", f.projection);
    object.set("normalMatrix", f.normalMatrix);
    object.set("lightPos", f.lightPos);
    object.set("viewPos", f.viewPos);
    object.set("lightColor", scene.light.color);
    object.set("objectColor", scene.objectColor);
    setPhong(object, scene.phong);
    glBindVertexArray(objectVao_.id());
    if (scene.mesh == MeshKind::Sphere) {
        glDrawArrays(GL_TRIANGLES, sphereFirst_, sphereCount_);
    } else {
        glDrawArrays(GL_TRIANGLES, 0, kCubeVertexCount);
    }

    if (scene.showLightCube) {
        gl::ShaderProgram& light = lightCubeProgram();
        light.use();
        light.set("model", f.lightCubeModel);
        light.set("view", f.view);
        light.set("projection", f.projection);
        light.set("lightColor", scene.light.color);
        glBindVertexArray(lightVao_.id());
        glDrawArrays(GL_TRIANGLES, 0, kCubeVertexCount);
    }
    glBindVertexArray(0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

}  // namespace phonglab
