// The matrices and lights a frame of a Scene is lit with, in the scene's lighting space.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace phonglab {

// One object (or one copy of the grid), ready to draw or to ray cast.
struct ObjectFrame {
    std::uint32_t index = 0;  // into Scene::objects: object 0 for every copy of the grid
    std::uint32_t copy = 0;   // which copy of the grid (0 when there is none)
    std::uint32_t mesh = 0;   // into LightingFrame::meshes
    // Scene::materials[materialIndex] resolved, its colours multiplied by tint (a copy of the
    // grid's; 1 otherwise). The GL side reads the index and the tint, the reference the material.
    std::uint32_t materialIndex = 0;
    glm::vec3 tint{1.0f};
    Material material;
    // The material's lighting maps (mapBits): their texels take the place of its colours, per
    // pixel (the GL side samples them, the reference too).
    std::uint8_t maps = 0;
    glm::mat4 model{1.0f};
    // Object space to lighting space: model (world space) or view * model (view space).
    glm::mat4 toLighting{1.0f};
    // transpose(inverse(mat3(toLighting))), or mat3(toLighting) when the scene turns it off.
    glm::mat3 normalMatrix{1.0f};
    // The model matrix mirrors (a negative determinant): the triangles' winding is reversed, so
    // the front faces are the clockwise ones and the edges' cross product points inwards.
    bool mirrored = false;
};

// The small unlit cube at a point or spot light.
struct LightCubeFrame {
    std::size_t light = 0;  // into Scene::lights
    glm::mat4 model{1.0f};  // translate(position) * scale(kLightCubeScale)
    glm::vec3 color{1.0f};
};

// Both renderers light a frame from this one struct, so world and view space differ only here.
struct LightingFrame {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::vec3 viewPos{0.0f};        // in lighting space: the camera (world) or the origin (view)
    glm::mat3 normalToWorld{1.0f};  // a lighting-space normal to world space (normals view)
    // The space the surfaces are lit in: the scene's, except under mixed-spaces (always view).
    LightingSpace surfaceSpace = LightingSpace::World;
    ShadingRules rules;
    // Some material gives a term a colour of its own: every object's colour is then each term's
    // sum times its colour (the Materials chapter's), else the lights' sum times the object
    // colour, exactly as the Basic Lighting chapter computes it.
    bool materialTermColours = false;
    std::vector<LightSource> lights;  // in lighting space
    std::vector<ObjectFrame> objects;
    std::vector<MeshSpec> meshes;            // each mesh the objects use, once
    std::vector<LightCubeFrame> lightCubes;  // empty when the scene hides them
};

LightingFrame lightingFrame(const Scene& scene);
// The same into `f`, reusing its storage: a renderer that keeps one frame allocates nothing once
// its lists have grown to the scene's size.
void lightingFrameInto(const Scene& scene, LightingFrame& f);

// How many objects the scene's frame has: the grid's copies and objects 1 onwards.
std::size_t frameObjectCount(const Scene& scene);
// The model matrix of the frame's object i (i < frameObjectCount), without building a frame.
glm::mat4 frameObjectModel(const Scene& scene, std::size_t i);

}  // namespace phonglab
