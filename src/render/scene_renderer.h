// SceneRenderer: draws a Scene into whatever framebuffer is bound, with the current GL context.
#pragma once

#include <map>
#include <span>

#include "geometry/vertex.h"
#include "gl/gl_object.h"
#include "gl/shader_program.h"
#include "render/shader_library.h"
#include "scene/scene.h"

namespace phonglab {

struct RendererOptions {
    // The chapter's cube has three faces wound clockwise; phonglab rewinds them and culls back
    // faces. The tests turn both off to prove the image does not change.
    bool cullBackFaces = true;
    bool useSeedWinding = false;
    bool wireframe = false;
};

class SceneRenderer {
  public:
    // Needs a current GL 3.3 context; compiles shaders lazily, on the first draw that needs them.
    explicit SceneRenderer(ShaderLibrary shaders = ShaderLibrary::fromEnvironment(),
                           RendererOptions options = {});

    // Clears and draws the scene into the bound framebuffer's (0, 0, scene.width, scene.height)
    // viewport; the aspect ratio comes from the same size.
    void draw(const Scene& scene);

    // Builds every shader variant now, so that errors surface before any drawing.
    void compileAll();

    RendererOptions& options() { return options_; }

    // GL names, for tests that inspect the vertex layout.
    GLuint vertexBuffer() const { return vbo_.id(); }
    GLuint objectVertexArray() const { return objectVao_.id(); }
    GLuint lightVertexArray() const { return lightVao_.id(); }

  private:
    gl::ShaderProgram& objectProgram(ShadingModel shading, LightingSpace space);
    gl::ShaderProgram& lightCubeProgram();

    ShaderLibrary shaders_;
    RendererOptions options_;
    // One VBO for everything: the cube's 36 vertices first (the lit cube and the light cube),
    // then the sphere's. Both VAOs read this same buffer, as the chapter's light cube does.
    TriangleList vertices_;
    GLint sphereFirst_ = 0;
    GLsizei sphereCount_ = 0;
    gl::BufferName vbo_;
    gl::VertexArrayName objectVao_;
    gl::VertexArrayName lightVao_;  // reads only the positions of the same VBO
    std::map<std::pair<ShadingModel, LightingSpace>, gl::ShaderProgram> objectPrograms_;
    gl::ShaderProgram lightCubeProgram_;
    bool lightCubeBuilt_ = false;
};

}  // namespace phonglab
