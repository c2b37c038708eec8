// The CPU reference renderer: ray casts a Scene, every object under every light, and shades it
// with the C++ lighting terms.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "geometry/mesh.h"
#include "image/image.h"
#include "image/texture_sampler.h"
#include "lighting/light_terms.h"
#include "lighting/map_texels.h"
#include "reference/ray_scene.h"
#include "reference/surface_id.h"
#include "scene/lighting_frame.h"
#include "scene/scene.h"

namespace phonglab {

struct ReferenceImage {
    Image color;
    std::vector<SurfaceId> surfaces;  // width * height, rows top first like color
    // Per pixel, a bit per channel (R 1, G 2, B 4) whose exact value sits within 0.02 of a
    // rounding tie (x.5 / 255): GL's float order may round it either way, so a 1/255 difference
    // there says nothing (phonglab check allows it; a flat face of such pixels moves the mean).
    // Bit kSampleEdgeBit: the pixel's maps are sampled on an edge where GL may take either side
    // (ReferenceHit::sampleEdge); a check leaves it out.
    std::vector<std::uint8_t> ties;
    const SurfaceId& surfaceAt(int x, int y) const {
        return surfaces[static_cast<std::size_t>(y) * color.width() + x];
    }
};

inline constexpr std::uint8_t kSampleEdgeBit = 8;
// Bit kWeightBoundBit: the texels the maps blend here differ by more than kWeightBoundContrast,
// so that a sampler cutting its filter weights to 4 bits (off by up to 1/16, times a light of
// up to 1.5: the least Vulkan allows, as the browsers' software WebGL does) may be off by more
// than the spine's 3/255.
inline constexpr std::uint8_t kWeightBoundBit = 16;
inline constexpr float kWeightBoundContrast = 32.0f / 255.0f;

// What a pixel centre's ray hit first, with everything the shading used.
struct ReferenceHit {
    SurfaceId surface;
    glm::vec3 fragPos{0.0f};  // lighting space, interpolated
    glm::vec3 normal{0.0f};   // lighting space, interpolated (or the face's), not normalized
    // Vertex evaluation: the interpolated vertex value (the lights' sum under the lit and clip
    // views, the view's colour under the others).
    glm::vec3 vertexLight{0.0f};
    glm::vec3 color{0.0f};  // the unclamped colour the view shows
    // The triangle hit: its corners in lighting space, what each passes on under vertex
    // evaluation (vertexLight's values), and the hit's barycentric weights (summing to 1).
    glm::vec3 corners[3] = {};
    glm::vec3 cornerNormals[3] = {};  // lighting space, not normalized (the face's when flat)
    glm::vec3 cornerLight[3] = {};
    glm::vec3 barycentric{0.0f};
    // With lighting maps (fragment evaluation): the texture coordinates at the pixel, their
    // change across its 2x2 quad (the level of detail's input) and the texels sampled there.
    std::uint8_t maps = 0;  // mapBit()s
    glm::vec2 uv{0.0f};
    UvDerivatives uvDerivatives;
    // The level of detail of the first map the material has (each map's size gives its own);
    // the mipmap filter's: nearest and linear read level 0 whatever it is.
    float levelOfDetail = 0.0f;
    MapTexels texels;
    // The maps' sample is on an edge GL may see on either side: under nearest filtering a uv
    // within kTexelEdge of a texel's edge (GL interpolates uv in floats, a few thousandths of a
    // texel from these doubles), or a pixel centre within kTriangleEdge of the triangle's edge
    // on the screen (GL snaps the corners to 1/256 pixel, so the pixel may be its neighbour's,
    // whose plane gives another level of detail), or under the uv view a uv within kWholeUvEdge
    // of a whole number, where fract() jumps, or within kHardConeEdge of a hard-edged spot's
    // cut-off.
    bool sampleEdge = false;
    float texelContrast = 0.0f;  // the largest of the maps' sampleContrast()
};

inline constexpr float kTexelEdge = 1.0f / 32.0f;     // in texels
inline constexpr float kTriangleEdge = 1.0f / 64.0f;  // in pixels
inline constexpr float kWholeUvEdge = 1.0f / 512.0f;  // in uv, for the uv view's fract()
// A hard-edged spot's edge (its two cut-offs the same: Light casters' 5.3), in theta's cosine:
// a browser's rasterizer interpolates FragPos to about 5e-3, which moves theta by some 3e-4
// at the chapter's 12.5 degrees; within this of the cut-off GL may be on either side.
inline constexpr float kHardConeEdge = 1e-3f;
// Cut-offs whose cosines differ by less are a hard edge too (a check's cone turned inside out by
// an outer cut-off a hair inside the inner one).
inline constexpr float kNearlyHardCone = 1e-5f;

// Prepares the scene's triangles once (a RayScene: each object an instance of its mesh); then any
// pixel can be traced, or the whole image on every core. For each pixel centre it casts the ray
// through the same view and projection as GL, takes the nearest front-facing triangle between the
// near and far planes, interpolates with the hit's barycentrics (which is what perspective-correct
// rasterization computes) and shades with light_terms. Vertex evaluation shades the three vertices
// and interpolates their colours; face normals come from the cross product of the edges.
class ReferenceRenderer {
  public:
    explicit ReferenceRenderer(const Scene& scene, const MeshSource& meshes = builtInMesh);
    ~ReferenceRenderer();
    ReferenceRenderer(const ReferenceRenderer&) = delete;
    ReferenceRenderer& operator=(const ReferenceRenderer&) = delete;

    std::optional<ReferenceHit> trace(int x, int y) const;
    ReferenceImage render() const;
    // Every pixel's ray, intersected and not shaded, on every core: how many hit something.
    // What the ray throughput is measured with.
    std::size_t castPrimaryRays() const;
    const LightingFrame& frame() const { return frame_; }

    // Every light's terms at a hit on an object (fragment evaluation's inputs).
    std::vector<LightTerms> termsAt(const ReferenceHit& hit) const;

  private:
    struct Prepared;
    // Pixel (x, y)'s ray in world space: from the near plane to the far plane.
    struct Ray {
        glm::dvec3 origin;
        glm::dvec3 direction;
    };
    Ray rayThrough(int x, int y) const;
    // The nearest front face on pixel (x, y)'s ray, if any.
    std::optional<RayHit> intersect(int x, int y) const;
    // The texture coordinates the hit triangle (of `model`) has where pixel (x, y)'s ray meets
    // its plane: what GL interpolates there, for a pixel of the quad off the triangle too. The
    // three of a quad's first pixel and its neighbours, from the triangle's corners placed once.
    struct QuadUvs {
        glm::vec2 first, right, above;
    };
    QuadUvs uvsOnPlane(int qx, int firstRow, int aboveRow, const Mesh& mesh, std::uint32_t prim,
                       const glm::mat4& model) const;
    // Whether pixel (x, y)'s centre is within kTriangleEdge of the triangle's edges on screen.
    bool nearTriangleEdge(int x, int y, const Mesh& mesh, std::uint32_t prim,
                          const glm::mat4& model) const;
    template <typename Row>
    void forEachRow(Row row) const;
    const Scene scene_;  // a copy: the renderer may outlive the caller's scene
    LightingFrame frame_;
    std::unique_ptr<Prepared> prepared_;
};

// The image of a scene with each object's own mesh.
ReferenceImage renderReference(const Scene& scene, const MeshSource& meshes = builtInMesh);

}  // namespace phonglab
