// Computes a LightingFrame for world or view space, the grid's copies included.
#include "scene/lighting_frame.h"

#include <cmath>

#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "lighting/light_animation.h"
#include "lighting/normal_matrix.h"

namespace phonglab {

namespace {

// The slot of `mesh` in f.meshes[0, count), adding it if it is not there. A string is assigned
// into a kept element, so a frame like the last one allocates nothing.
std::uint32_t meshSlot(LightingFrame& f, std::size_t& count, const MeshSpec& mesh) {
    for (std::size_t i = 0; i < count; ++i) {
        if (f.meshes[i] == mesh) return static_cast<std::uint32_t>(i);
    }
    if (count < f.meshes.size()) {
        f.meshes[count] = mesh;
    } else {
        f.meshes.push_back(mesh);
    }
    return static_cast<std::uint32_t>(count++);
}

}  // namespace

std::size_t frameObjectCount(const Scene& scene) {
    const glm::ivec3& g = scene.grid;
    return scene.objects.size() - 1 +
           static_cast<std::size_t>(g.x) * static_cast<std::size_t>(g.y) *
               static_cast<std::size_t>(g.z);
}

glm::mat4 frameObjectModel(const Scene& scene, std::size_t i) {
    const std::size_t copies = frameObjectCount(scene) - (scene.objects.size() - 1);
    if (i >= copies) return modelMatrix(scene.objects.at(i - copies + 1));
    return copies == 1 ? modelMatrix(scene.objects[0]) : gridCopy(scene, i).model;
}

LightingFrame lightingFrame(const Scene& scene) {
    LightingFrame f;
    lightingFrameInto(scene, f);
    return f;
}

void lightingFrameInto(const Scene& scene, LightingFrame& f) {
    f.view = viewMatrix(scene.camera);
    const float aspect = static_cast<float>(scene.width) / static_cast<float>(scene.height);
    f.projection = projectionMatrix(scene.camera, aspect);
    const Mistake mistake = scene.shading.mistake;
    const bool viewSpace = scene.shading.space == LightingSpace::View;
    // mixed-spaces: the surface goes to view space, the light and the camera stay in world space.
    const bool surfaceInView = viewSpace || mistake == Mistake::MixedSpaces;
    const bool lightsInView = viewSpace && mistake != Mistake::MixedSpaces;
    // In view space the camera is the origin; a viewer elsewhere is carried there by the view.
    f.viewPos = !lightsInView  ? viewerPosition(scene)
                : scene.viewer ? glm::vec3(f.view * glm::vec4(*scene.viewer, 1.0f))
                               : glm::vec3(0.0f);
    if (mistake == Mistake::ViewPosOrigin) f.viewPos = glm::vec3(0.0f);  // never set
    // The view's rotation is orthonormal: its inverse is its transpose.
    f.surfaceSpace = surfaceInView ? LightingSpace::View : LightingSpace::World;
    f.normalToWorld = surfaceInView ? glm::transpose(glm::mat3(f.view)) : glm::mat3(1.0f);
    f.materialTermColours = needsTermColours(scene.materials);
    f.rules = {scene.shading.specular == SpecularModel::Blinn, scene.shading.specularGuard,
               mistake};

    f.lights.clear();
    f.lightCubes.clear();
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        const glm::vec3 worldPos = effectiveLightPosition(scene, i);
        LightSource s;
        s.kind = l.kind;
        s.ambientFalloff = l.ambientFalloff;
        s.position = lightsInView ? glm::vec3(f.view * glm::vec4(worldPos, 1.0f)) : worldPos;
        const glm::vec3 worldDirection = effectiveLightDirection(scene, i);
        s.direction = lightsInView ? glm::mat3(f.view) * worldDirection : worldDirection;
#define PHONGLAB_COPY_LIGHT_FIELD(name, ...) s.name = l.name;
        PHONGLAB_LIGHT_FIELDS(PHONGLAB_COPY_LIGHT_FIELD)
#undef PHONGLAB_COPY_LIGHT_FIELD
        s.ambient = l.ambient.value_or(l.color);
        s.diffuse = l.diffuse.value_or(l.color);
        s.specular = l.specular.value_or(l.color);
        s.termColours = l.ambient || l.diffuse || l.specular;
        glm::vec3 cubeColor = l.color;
        if (i == 0 && scene.lightColorAnimation) {
            // As the chapter's render loop sets light.ambient, .diffuse and .specular.
            s.color = cubeColor = animatedLightColor(scene.colorTime);
            s.diffuse = s.color * 0.5f;
            s.ambient = s.diffuse * 0.2f;
            s.specular = glm::vec3(1.0f);
            s.termColours = true;
        }
        s.cosInner = std::cos(glm::radians(l.cutoffDegrees.x));
        s.cosOuter = std::cos(glm::radians(l.cutoffDegrees.y));
        f.lights.push_back(s);
        // None at the eye for the flashlight: the chapter draws none, and it would fill the view.
        if (scene.lightCubes && hasPosition(l.kind) && !l.followCamera) {
            f.lightCubes.push_back({i, lightCubeModelMatrix(worldPos), cubeColor});
        }
    }

    const bool useNormalMatrix = scene.shading.normalMatrix && mistake != Mistake::NoNormalMatrix;
    auto add = [&](std::uint32_t index, std::uint32_t copy, std::uint32_t mesh,
                   std::size_t material, const glm::vec3& tint, const glm::mat4& model) {
        ObjectFrame& of = f.objects.emplace_back();
        of.index = index;
        of.copy = copy;
        of.mesh = mesh;
        of.materialIndex = static_cast<std::uint32_t>(material);
        of.tint = tint;
        of.material = resolveMaterial(scene.materials.at(material), tint);
        of.maps = mapBits(scene.materials[material]);
        of.model = model;
        of.toLighting = surfaceInView ? f.view * model : model;
        of.mirrored = glm::determinant(glm::mat3(model)) < 0.0f;
        of.normalMatrix = useNormalMatrix ? normalMatrix(of.toLighting) : glm::mat3(of.toLighting);
    };
    f.objects.clear();
    f.objects.reserve(frameObjectCount(scene));
    std::size_t meshCount = 0;
    const Object& first = scene.objects.at(0);
    const std::uint32_t firstMesh = meshSlot(f, meshCount, first.mesh);
    const std::size_t copies = frameObjectCount(scene) - (scene.objects.size() - 1);
    if (copies == 1) {
        add(0, 0, firstMesh, static_cast<std::size_t>(first.material), glm::vec3(1.0f),
            modelMatrix(first));
    } else {
        for (std::size_t k = 0; k < copies; ++k) {
            const GridCopy c = gridCopy(scene, k);
            add(0, static_cast<std::uint32_t>(k), firstMesh, c.materialIndex, c.tint, c.model);
        }
    }
    for (std::size_t i = 1; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        const std::uint32_t mesh = o.mesh == scene.objects[i - 1].mesh
                                       ? f.objects.back().mesh
                                       : meshSlot(f, meshCount, o.mesh);
        add(static_cast<std::uint32_t>(i), 0, mesh, static_cast<std::size_t>(o.material),
            glm::vec3(1.0f), modelMatrix(o));
    }
    f.meshes.resize(meshCount);
}

}  // namespace phonglab
