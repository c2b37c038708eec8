// The pixel ledger: every figure of the lighting at one pixel, from the CPU reference (here) and
// from the GL shader (render/gpu_ledger.h), in one struct so the two can be set side by side.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "geometry/mesh.h"
#include "lighting/map_texels.h"
#include "reference/surface_id.h"
#include "scene/scene.h"

namespace phonglab {

// One light's part, in the lighting space of the scene it was made from.
struct LightLedger {
    glm::vec3 toLight{0.0f};    // L
    glm::vec3 toViewer{0.0f};   // V
    glm::vec3 reflected{0.0f};  // R
    glm::vec3 halfway{0.0f};    // H
    float distance = 0.0f;
    float attenuation = 1.0f;
    float spot = 1.0f;
    float nDotL = 0.0f;
    float rDotV = 0.0f;
    float nDotH = 0.0f;
    // Contributions to the colour: already times the light's and the material's colour.
    glm::vec3 ambient{0.0f};
    glm::vec3 diffuse{0.0f};
    glm::vec3 specular{0.0f};
};

// Each figure of a light's ledger once, for everything that lists them (the difference of two
// ledgers, `explain --json`, the web page's figures) and for reading them from the GL ledger's
// pass: its names, its member, and where object.frag's LEDGER variant writes it.
struct LightLedgerField {
    std::string_view key;    // explain --json's ("to_light")
    std::string_view label;  // the page's and the panel's ("L")
    glm::vec3 LightLedger::*vector = nullptr;
    float LightLedger::*scalar = nullptr;
    int output = -1;    // the light pass's output, -1 for V (the shared pass has it)
    int component = 0;  // a scalar's component there (a vector is xyz)
};
inline constexpr LightLedgerField kLightLedgerFields[] = {
    {"to_light", "L", &LightLedger::toLight, nullptr, 0, 0},
    {"to_viewer", "V", &LightLedger::toViewer, nullptr, -1, 0},
    {"reflected", "R", &LightLedger::reflected, nullptr, 1, 0},
    {"halfway", "H", &LightLedger::halfway, nullptr, 2, 0},
    {"distance", "distance", nullptr, &LightLedger::distance, 3, 0},
    {"attenuation", "attenuation", nullptr, &LightLedger::attenuation, 3, 1},
    {"spot", "spot", nullptr, &LightLedger::spot, 3, 2},
    {"n_dot_l", "N.L", nullptr, &LightLedger::nDotL, 3, 3},
    {"r_dot_v", "R.V", nullptr, &LightLedger::rDotV, 4, 0},
    {"n_dot_h", "N.H", nullptr, &LightLedger::nDotH, 4, 1},
    {"ambient", "ambient", &LightLedger::ambient, nullptr, 5, 0},
    {"diffuse", "diffuse", &LightLedger::diffuse, nullptr, 6, 0},
    {"specular", "specular", &LightLedger::specular, nullptr, 7, 0},
};

// The order the lab's panel and the web page list a light's figures: the dot products the terms
// are made of, the vectors they are made of, the falloff, the three contributions.
inline constexpr std::string_view kLightLedgerShownOrder[] = {
    "N.L",      "R.V",         "N.H",  "L",       "V",       "R",       "H",
    "distance", "attenuation", "spot", "ambient", "diffuse", "specular"};

// Vertex evaluation (Gouraud): the triangle's corners, what they were lit with, and the weights.
struct GouraudLedger {
    glm::vec3 corners[3] = {};       // lighting space
    glm::vec3 cornerColors[3] = {};  // each corner's lit colour (material colour included)
    glm::vec3 barycentric{0.0f};
    glm::vec3 interpolated{0.0f};  // what the pixel shows: the corners' colours, weighted
};

// The Lighting maps chapter's figures at the pixel: where it samples and what.
struct MapLedger {
    glm::vec2 uv{0.0f};
    // The level of detail (the reference's; GL 3.3 cannot report its own): the mip level the
    // mipmap filter reads, below 0 magnified; nearest and linear read level 0 whatever it is.
    float levelOfDetail = 0.0f;
    MapTexels texels;  // as sampled, before a grid copy's tint
};

// The triangle under the pixel: its corners and their normals (lighting space, not normalized;
// the face's when flat) and the pixel's weights of them, what per-vertex values interpolate.
struct TriangleLedger {
    glm::vec3 corners[3] = {};
    glm::vec3 cornerNormals[3] = {};
    glm::vec3 barycentric{0.0f};
};

struct PixelLedger {
    SurfaceKind hit = SurfaceKind::Background;
    std::size_t index = 0;   // the frame's object (see ObjectFrame), or the light of a light cube
    std::size_t object = 0;  // the scene's object: 0 for every copy of the grid
    std::size_t copy = 0;    // which copy of the grid
    Material material;       // the object's, as lit (a grid's copy is tinted)
    glm::vec3 position{0.0f};
    glm::vec3 normalInterpolated{0.0f};  // before normalize()
    glm::vec3 normal{0.0f};              // N
    std::vector<LightLedger> lights;
    // Per-fragment lighting's colour: the sum of every light's three contributions.
    glm::vec3 fragmentColor{0.0f};
    std::optional<GouraudLedger> gouraud;    // under vertex evaluation
    std::optional<TriangleLedger> triangle;  // an object's
    std::optional<MapLedger> maps;           // when the material has lighting maps
    // What the pixel's colour is before the framebuffer clamps it (fragmentColor, or under
    // vertex evaluation the interpolated corners' colours).
    glm::vec3 colorUnclamped{0.0f};
};

// The CPU reference's ledger of pixel (x, y) (x right, y down from the top-left pixel; its
// centre is used) of `scene`, for the lit colour (the scene's view is not used).
PixelLedger referenceLedger(const Scene& scene, int x, int y,
                            const MeshSource& meshes = builtInMesh);

// The largest difference of any figure of the two ledgers, each relative to max(1, |b's|).
double ledgerDifference(const PixelLedger& a, const PixelLedger& b);

}  // namespace phonglab
