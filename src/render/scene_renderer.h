// SceneRenderer: draws a Scene into whatever framebuffer is bound, with the current GL context.
#pragma once

#include <array>
#include <map>
#include <optional>

#include "geometry/mesh.h"
#include "gl/gl_features.h"
#include "gl/gl_object.h"
#include "gl/render_state.h"
#include "gl/shader_program.h"
#include "gl/uniform_buffer.h"
#include "image/pixel_rect.h"
#include "render/frame_plan.h"
#include "render/gpu_mesh.h"
#include "render/instance_data.h"
#include "render/learner_program.h"
#include "render/map_texture.h"
#include "render/pipeline_key.h"
#include "render/program_cache.h"
#include "render/render_path.h"
#include "render/shader_library.h"
#include "render/uniform_blocks.h"
#include "scene/overlay_lines.h"
#include "scene/scene.h"

namespace phonglab {

// What a renderer is, fixed when it is made: the tests' and benchmarks' switches.
// Where the scene goes in the bound framebuffer: its size is the scene's, the origin is here.
struct ViewportOrigin {
    int x = 0;
    int y = 0;  // GL's: from the bottom
};

struct RendererOptions {
    // The chapter's cube has three faces wound clockwise; phonglab rewinds them and culls back
    // faces. The tests turn both off to prove the image does not change.
    bool cullBackFaces = true;
    bool useSeedWinding = false;
    RenderPath path = RenderPath::Instanced;
    // The instanced path leaves out objects hidden behind nearer ones (tests turn it off to
    // show that the image does not change). Not in wireframe, where hidden edges show.
    bool occlusionCulling = true;
};

// What one draw makes, given with the call: the renderer keeps no per-draw state, so a draw
// that throws (a variant that does not build while shaders are live) cannot leave the next one
// drawing a ledger page or one pixel (the lab never recovered when it had to restore options).
struct DrawDescription {
    // Where the scene goes in the bound framebuffer: its size is the scene's.
    ViewportOrigin origin;
    // Only this part of the viewport is cleared and drawn: one pixel for the pixel ledger, which
    // need not pay for the rest; the right of the divider for the lab's split view.
    std::optional<PixelRect> region;
    // The output: the colour, one term of one light (a term view's float), or, with
    // `ledgerPage`, the pixel ledger's eight float outputs of that pass (see object.frag).
    std::optional<TermOutput> termOutput;
    std::optional<int> ledgerPage;
    bool wireframe = false;
    // World-space lines over the scene (the inspected point's arrows); none when null.
    const OverlayLines* overlays = nullptr;
    // The learner's own program draws the lit objects instead of phonglab's (the chapter's
    // interface: --vertex and --fragment); the light cubes stay phonglab's. None when null.
    const LearnerProgram* learner = nullptr;
    // False: the caller has cleared the viewport (colour to the scene's background, depth to 1)
    // already. The lab clears its whole window at once: llvmpipe clears part of a framebuffer
    // (the scissored viewport beside the panel) by drawing a quad, ~4 ms at 1560x1080, and all
    // of it for next to nothing.
    bool clear = true;

    // Each a copy with one field set, to say a draw in one expression:
    // DrawDescription{}.at({panel, 0}).withWireframe(true).
    DrawDescription at(ViewportOrigin o) const { return with(&DrawDescription::origin, o); }
    DrawDescription inRegion(PixelRect r) const { return with(&DrawDescription::region, r); }
    DrawDescription withTerm(TermOutput t) const { return with(&DrawDescription::termOutput, t); }
    DrawDescription withLedgerPage(int page) const {
        return with(&DrawDescription::ledgerPage, page);
    }
    DrawDescription withWireframe(bool on) const { return with(&DrawDescription::wireframe, on); }
    DrawDescription alreadyCleared() const { return with(&DrawDescription::clear, false); }
    DrawDescription withOverlays(const OverlayLines& lines) const {
        return with(&DrawDescription::overlays, &lines);
    }
    DrawDescription withProgram(const LearnerProgram& p) const {
        return with(&DrawDescription::learner, &p);
    }

  private:
    template <typename Field, typename Value>
    DrawDescription with(Field DrawDescription::*field, Value v) const {
        DrawDescription d = *this;
        d.*field = v;
        return d;
    }
};

// What the last draw did, for the benchmarks and the tests of culling and batching.
struct DrawStats {
    std::size_t objects = 0;    // in the frame (the grid's copies counted)
    std::size_t culled = 0;     // outside the view frustum, not drawn
    std::size_t occluded = 0;   // hidden behind nearer objects (the occlusion buffer), not drawn
    std::size_t drawCalls = 0;  // the lit objects' draws (light cubes, edges and lines not counted)
};

// The output's encoding a draw applies: the scene's, but linear for the learner's program,
// which writes its colour as it is (the background and light cubes beside it not encoded
// either). And the background colour a draw clears to, so encoded: for a caller that clears
// itself (DrawDescription::alreadyCleared).
Gamma drawnGamma(const Scene& scene, const DrawDescription& d);
glm::vec3 drawnBackground(const Scene& scene, const DrawDescription& d);

class SceneRenderer {
  public:
    // Needs a current GL 3.3 context; compiles shaders lazily, on the first draw that needs them,
    // and uploads each mesh on the first draw that uses it (from `meshes`).
    explicit SceneRenderer(ShaderLibrary shaders = ShaderLibrary::fromEnvironment(),
                           RendererOptions options = {}, MeshSource meshes = builtInMesh);

    // Clears and draws the scene into a scene.width x scene.height viewport of the bound
    // framebuffer at `d.origin` as `d` describes; nothing outside it is touched.
    void draw(const Scene& scene, const DrawDescription& d = {});

    // Builds the 16 object variants of evaluate x normals x space x specular model for the
    // lights, lighting model, view, mistake and guard of `scene`, and the light cube, edge and
    // line programs, now: errors surface before any drawing, and switching the shading does not
    // stall a frame. Another model (custom), view, mistake or guard is built when first drawn.
    void compileAll(const Scene& scene);

    const RendererOptions& options() const { return options_; }
    const ShaderLibrary& shaders() const { return shaders_; }
    const DrawStats& lastDrawStats() const { return stats_; }

    // GL names and programs, for tests that inspect the vertex layout and the blocks: the
    // chapter's cube's buffer and its two vertex arrays (the lit cube's and the light cube's).
    GLuint vertexBuffer() const { return cube_.vertexBuffer(); }
    GLuint objectVertexArray() const { return cube_.vertexArray(); }
    GLuint lightVertexArray() const { return lightVao_.id(); }
    // Meshes uploaded and kept (the chapter's cube not counted).
    std::size_t uploadedMeshes() const { return meshes_.size(); }
    gl::ShaderProgram& objectProgram(const PipelineKey& key);
    // The light cubes' program (edges: the objects' edges in one colour), of the current path.
    gl::ShaderProgram& lightCubeProgram(bool edges = false);
    gl::ShaderProgram& lineProgram();

    // Live shaders: the programs assembled from any of `changedFiles` (the library's names,
    // "lighting.glsl") are built again from the files as they are now. Those drawn since the
    // last reload are built at once; the others when next drawn. A program that fails keeps its
    // last good build, so the image stays, and the compiler's messages are kept until the next
    // reload. Returns how many programs the change touched.
    std::size_t reloadShaders(const std::vector<std::string>& changedFiles);
    // Whether any program built so far was assembled from `file` (a library name).
    bool usesShaderFile(const std::string& file) const;
    // The compiler's messages since the last reload (file:line:column, each with its source
    // line); empty when everything built.
    const std::string& shaderErrors() const { return programs_.errors(); }
    // How many programs are built and kept (every variant asked for so far).
    std::size_t programCount() const;

  private:
    ProgramCache::Build buildProgram(const ProgramKey& key);
    ProgramCache::Build buildObjectProgram(const PipelineKey& key);
    ProgramCache::Build buildLightCubeProgram(bool naive, bool edges, bool srgb);
    ProgramCache::Build buildLineProgram();
    // The cubes' and edges' program, naive when the objects' is (a learner's draw is not).
    // The edges are lines over the image, not its colour: never encoded.
    static ProgramKey cubeKey(bool edges, bool naive, Gamma gamma = Gamma::Linear) {
        return {edges ? Pass::Edges : Pass::LightCube, {}, naive, !edges && gamma == Gamma::Srgb};
    }

    // A pass's program and its render state, baked together (sokol's pipeline): what a draw
    // of that pass needs, applied in one place (apply) and nowhere else.
    struct Pipeline {
        ProgramKey program;
        gl::RenderState state;
    };
    // `object` is the objects' variant (Pass::Object); `depthTested`, for Pass::Lines.
    Pipeline pipeline(Pass pass, const PipelineKey& object, const DrawDescription& d,
                      bool depthTested = true) const;
    // Once a pass: its program in use and its state set.
    gl::ShaderProgram& apply(const Pipeline& p);
    // Within a pass, for a run (or, on the naive path, an object) of mirroring model matrices,
    // whose front faces are the clockwise ones: the winding alone changes, nothing is looked up.
    void applyWinding(const Pipeline& p, bool mirrored);

    // Consecutive instances drawn with one call: one mesh, one winding, one set of maps.
    struct InstanceRun {
        const GpuMesh* mesh = nullptr;
        std::size_t slot = 0;  // the mesh's LightingFrame::meshes slot
        bool mirrored = false;
        std::uint32_t mapSet = 0;  // PlannedRun::mapSet
        std::size_t first = 0;     // into instances_
        std::size_t count = 0;
    };
    const GpuMesh& meshFor(const MeshSpec& spec, bool corners);
    // The objects' pipeline for `mapSet` (PlannedRun::mapSet): `key` sampling that material's
    // maps, which are bound to their units here. Throws MeshError when `mesh` has no texture
    // coordinates for them.
    Pipeline mappedPipeline(const Scene& scene, const PipelineKey& key, const DrawDescription& d,
                            std::uint32_t mapSet, const GpuMesh& mesh, const MeshSpec& spec);
    // Each of `m`'s maps on its unit (render/map_texture.h), texture 0 where it has none, or
    // with `colours` (a learner's program) a texel of that material's colour for the diffuse and
    // specular maps it lacks: the program then draws the colour phonglab's does.
    void bindMaps(const Scene& scene, const MaterialSpec& m, const Material* colours = nullptr);
    void dropUnusedMeshes();

    gl::GlFeatures features_;  // first: the shaders' dialect follows it
    gl::RenderStateApplier renderState_;
    ShaderLibrary shaders_;
    RendererOptions options_;
    MeshSource meshSource_;
    // The chapter's cube (the lit cube and every light cube), and every other mesh drawn.
    GpuMesh cube_;
    std::map<std::pair<MeshSpec, bool>, GpuMesh> meshes_;  // by (spec, corners)
    int drawsSinceSweep_ = 0;
    gl::VertexArrayName lightVao_;  // reads only the positions of the cube's VBO
    gl::UniformBuffer<std140::FrameBlock> frameBlock_;
    gl::UniformBuffer<std140::MaterialBlock> materialBlock_;
    std140::MaterialBlock materials_{};  // 16 KiB, filled each frame without an allocation
    ProgramCache programs_;              // every pass's
    MapTextureCache mapTextures_;        // the materials' lighting maps
    gl::BufferName lineVbo_;             // the overlay lines of the frame, uploaded each frame
    gl::VertexArrayName lineVao_;
    std::vector<float> lineVertices_;  // kept to avoid an allocation a frame

    // Kept from frame to frame, so that a frame like the last one allocates nothing.
    LightingFrame frame_;
    std::vector<const GpuMesh*> slotMeshes_;  // by LightingFrame::meshes slot
    std::vector<MeshExtent> slotExtents_;     // the same, as the plan sees them
    FramePlanner planner_;
    std::vector<InstanceData> instances_;  // the frame's objects in drawing order, light cubes last
    std::vector<InstanceRun> runs_;
    // The instance data, in three buffers taken in turn: a GPU may still be drawing from the
    // last frame's while this one is written, and writing into a buffer in use makes the driver
    // wait (or copy).
    struct InstanceBuffer {
        gl::BufferName vbo = gl::makeBuffer();
        std::size_t capacity = 0;  // in instances, of its storage
    };
    std::array<InstanceBuffer, 3> instanceBuffers_;
    std::size_t instanceBuffer_ = 0;  // this frame's
    DrawStats stats_;

    // --- The passes (object_pass.cpp, light_cube_pass.cpp, line_pass.cpp) ---------------------
    // The instanced path's plan as runs of instances_ (runs_), for the objects and the edges.
    void planRuns(const LightingFrame& f, const Scene& scene, const DrawDescription& d);
    void drawInstancedObjects(const LightingFrame& f, const Scene& scene, const DrawDescription& d,
                              const PipelineKey& key);
    void drawInstancedEdges(const PipelineKey& key, const DrawDescription& d);
    // The chapter's way, each object's uniforms set by name: the lit objects (Pass::Object) or
    // their edges (Pass::Edges).
    void drawNaiveObjects(const LightingFrame& f, const Scene& scene, const DrawDescription& d,
                          const PipelineKey& key, Pass pass);
    static void setNaiveCamera(const gl::ShaderProgram& p, const LightingFrame& f);
    // The lit objects with the learner's program, each with the chapter's uniforms.
    void drawLearnerObjects(const LightingFrame& f, const Scene& scene, const DrawDescription& d,
                            const PipelineKey& key);
    // Every light cube: instanced (their instances from `firstInstance`), or on the naive path
    // one draw each.
    void drawLightCubes(const LightingFrame& f, const DrawDescription& d, const PipelineKey& key,
                        std::size_t firstInstance);
    void uploadInstances();
    void drawRun(const InstanceRun& run, GLuint vao);
    void drawLines(const std::vector<OverlayLine>& lines, const DrawDescription& d,
                   bool depthTested);
};

}  // namespace phonglab
