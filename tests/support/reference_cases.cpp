// The GL reference table's scenes (reference_cases.h).
#include "support/reference_cases.h"

#include <stdexcept>

#include "geometry/mesh_spec.h"
#include "support/shading_shorthand.h"

namespace phonglab::test {

Scene makeScene(const SceneCase& c) {
    Scene s;
    // Small enough to keep the suite quick, large enough for thousands of interior pixels.
    s.width = 320;
    s.height = 240;
    // The view these cases were made for: the chapter's, the default before it changed.
    s.camera.position = {3.4f, 1.8f, 3.2f};
    s.camera.target = {0.3f, 0.3f, 0.5f};
    c.setup(s);
    return s;
}

namespace {
std::function<void(Scene&)> model(ShadingModel m, LightingSpace sp) {
    return [m, sp](Scene& s) {
        useShading(s, m);
        s.shading.space = sp;
    };
}

// The sphere is smaller than the cube: come closer so that it fills a good part of the view.
void sphereClose(Scene& s) {
    s.objects[0].mesh = meshSpecOf("sphere");
    s.camera.position = {1.5f, 0.9f, 1.6f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.lights[0].position = {0.3f, 0.7f, 1.1f};
}

}  // namespace

const std::vector<SceneCase>& referenceCases() {
    static const std::vector<SceneCase> table = {
        {"phong_world", model(ShadingModel::Phong, LightingSpace::World)},
        {"phong_view", model(ShadingModel::Phong, LightingSpace::View)},
        {"gouraud_world", model(ShadingModel::Gouraud, LightingSpace::World)},
        {"gouraud_view", model(ShadingModel::Gouraud, LightingSpace::View)},
        {"blinn_world", model(ShadingModel::Blinn, LightingSpace::World)},
        {"blinn_view", model(ShadingModel::Blinn, LightingSpace::View)},
        {"flat_world", model(ShadingModel::Flat, LightingSpace::World)},
        {"flat_view", model(ShadingModel::Flat, LightingSpace::View)},
        {"nonuniform_rotated_phong",
         [](Scene& s) {
             s.objects[0].scale = {0.6f, 1.4f, 1.6f};
             s.objects[0].rotate.degrees = 30.0f;
             s.objects[0].rotate.axis = {1.0f, 0.3f, 0.5f};
         }},
        {"nonuniform_rotated_gouraud_view",
         [](Scene& s) {
             s.objects[0].scale = {0.6f, 1.4f, 1.6f};
             s.objects[0].rotate.degrees = -50.0f;
             s.objects[0].rotate.axis = {0.0f, 1.0f, 0.2f};
             useShading(s, "gouraud");
             s.shading.space = LightingSpace::View;
         }},
        {"large_highlight_phong",
         [](Scene& s) {
             // Light close in front of the +z face and low shininess: a highlight most of a face.
             s.camera.position = {0.4f, 0.9f, 3.0f};
             s.camera.target = {0.0f, 0.0f, 0.0f};
             s.lights[0].position = {0.2f, 0.5f, 1.3f};
             s.materials[0].shininess = 4.0f;
             s.materials[0].specular = 1.0f;
             s.materials[0].color = {0.5f, 0.3f, 0.2f};
         }},
        {"large_highlight_blinn_view",
         [](Scene& s) {
             s.camera.position = {0.4f, 0.9f, 3.0f};
             s.camera.target = {0.0f, 0.0f, 0.0f};
             s.lights[0].position = {0.2f, 0.5f, 1.3f};
             s.materials[0].shininess = 6.0f;
             s.materials[0].color = {0.4f, 0.4f, 0.3f};
             useShading(s, "blinn");
             s.shading.space = LightingSpace::View;
         }},
        {"grazing_light",
         [](Scene& s) {
             // Just above the top face's plane: N.L near 0 across the top.
             s.lights[0].position = {3.0f, 0.56f, 0.2f};
             s.materials[0].ambient = 0.1f;
         }},
        {"colours_and_strengths",
         [](Scene& s) {
             s.materials[0].color = {0.2f, 0.6f, 0.9f};
             s.lights[0].color = {1.0f, 0.8f, 0.6f};
             s.background = {0.3f, 0.25f, 0.2f};
             s.materials[0].ambient = 0.2f;
             s.materials[0].diffuse = 0.7f;
             s.materials[0].specular = 1.0f;
             s.materials[0].shininess = 128.0f;
         }},
        {"animated_light_blinn",
         [](Scene& s) {
             s.time = 2.0;
             useShading(s, "blinn");
         }},
        {"specular_guard_off",
         [](Scene& s) {
             // Light below the top face's plane but above the +x face: the chapter's formula
             // leaks a highlight onto the top face.
             s.lights[0].position = {2.0f, 0.3f, 0.3f};
             s.camera.position = {-2.4f, 2.2f, 1.0f};
             s.camera.target = {0.0f, 0.0f, 0.0f};
             s.shading.specularGuard = false;
             s.materials[0].shininess = 4.0f;
         }},
        {"translated_wide_fov_no_light_cube",
         [](Scene& s) {
             s.objects[0].translate = {0.9f, 0.3f, 0.8f};
             s.camera.fovDegrees = 60.0f;
             s.lightCubes = false;
         }},
        {"sphere_phong_nonuniform",
         [](Scene& s) {
             sphereClose(s);
             s.objects[0].scale = {0.6f, 1.4f, 1.6f};
             s.objects[0].rotate.degrees = 30.0f;
             s.objects[0].rotate.axis = {1.0f, 1.0f, 0.0f};
         }},
        {"sphere_normal_matrix_off",
         [](Scene& s) {
             sphereClose(s);
             s.objects[0].scale = {0.6f, 1.4f, 1.6f};
             s.objects[0].rotate.degrees = 30.0f;
             s.objects[0].rotate.axis = {1.0f, 1.0f, 0.0f};
             s.shading.normalMatrix = false;  // the reference makes the same mistake on purpose
         }},
        {"sphere_gouraud_view",
         [](Scene& s) {
             sphereClose(s);
             useShading(s, "gouraud");
             s.shading.space = LightingSpace::View;
         }},
        {"sphere_blinn_low_shininess",
         [](Scene& s) {
             sphereClose(s);
             useShading(s, "blinn");
             s.materials[0].shininess = 6.0f;
         }},
        {"sphere_flat",
         [](Scene& s) {
             sphereClose(s);
             useShading(s, "flat");
             s.objects[0].scale = {1.2f, 0.8f, 1.0f};
         }},
        {"over_bright_light",
         [](Scene& s) {
             s.lights[0].color = {3.0f, 2.0f, 0.5f};
             s.materials[0].ambient = 0.05f;
             useShading(s, "gouraud");
         }},
        // Light casters' 5.3: a hard-edged cone (the two cut-offs the same) across the cube's
        // face, its ambient unattenuated, the chapter's falloff.
        {"spot_hard_edge_ambient_unattenuated",
         [](Scene& s) {
             Light& l = s.lights[0];
             l.kind = LightKind::Spot;
             l.position = {-0.6f, 0.4f, 2.4f};
             l.direction = {0.75f, -0.3f, -2.4f};
             l.cutoffDegrees = {12.5f, 12.5f};
             l.attenuation = {1.0f, 0.09f, 0.032f};
             l.ambientFalloff = AmbientFalloff::None;
             // Not 0.3: 0.3 * 255 is 76.5, where a last-bit difference rounds either way.
             s.materials[0].ambient = 0.25f;
         }},
        // Multiple lights' spot: the ambient attenuated and coned, a soft edge across the face.
        {"spot_ambient_coned",
         [](Scene& s) {
             Light& l = s.lights[0];
             l.kind = LightKind::Spot;
             l.position = {-0.6f, 0.4f, 2.4f};
             l.direction = {0.75f, -0.3f, -2.4f};
             l.cutoffDegrees = {8.0f, 15.0f};
             l.attenuation = {1.0f, 0.09f, 0.032f};
             l.ambientFalloff = AmbientFalloff::AttenuatedAndCone;
             s.materials[0].ambient = 0.3f;
         }},
    };
    return table;
}

Scene sceneNamed(const std::string& name) {
    for (const SceneCase& c : referenceCases()) {
        if (c.name == name) return makeScene(c);
    }
    throw std::invalid_argument("no scene case " + name);
}

}  // namespace phonglab::test
