// The reference's scene for an exercise.
#include "exercise/expected_scene.h"

namespace phonglab {

Scene shadedFor(const ExerciseTraits& t, Scene s, Mistake mistake) {
    s.shading.evaluate = t.evaluate;
    s.shading.specular = t.specularModel;
    s.shading.space = t.space;
    s.shading.normals = NormalSource::Interpolated;
    s.shading.model = LightingModel::Chapter;
    s.shading.mistake = mistake;
    return s;
}

Scene expectedScene(Exercise e, const BatteryScene& b, const LearnerConstants& c, Mistake mistake) {
    Scene s = shadedFor(e->traits, b.scene, mistake);
    MaterialSpec& m = s.materials.at(0);
    switch (e->traits.uniforms) {
        case ExerciseUniforms::Maps:
            // The learner changes the map phonglab binds (exercise 1 inverts it), so the
            // reference reads the changed one.
            if (!e->maps.expectedSpecular.empty()) {
                m.map(MapSlot::Specular) = std::string(e->maps.expectedSpecular);
            }
            // The maps' texels take the colours' place, so the scales are the strengths' (1 in
            // the battery: the light's terms carry the chapter's 0.2, 0.5 and 1).
            m.ambient *= c.ambient;
            m.diffuse *= c.diffuse;
            m.specular *= c.specular;
            m.shininess *= c.shininess;
            break;
        case ExerciseUniforms::Materials: {
            // The table's colours and exponent scaled: the uniforms as the images have them.
            auto scale = [](std::optional<glm::vec3>& colour, float k) {
                if (colour) *colour *= k;
            };
            scale(m.ambientColor, c.ambient);
            scale(m.diffuseColor, c.diffuse);
            scale(m.specularColor, c.specular);
            m.shininess *= c.shininess;
            break;
        }
        case ExerciseUniforms::Constants:
            m.ambient = c.ambient;
            m.diffuse = c.diffuse;
            m.specular = e->traits.specular ? c.specular : 0.0f;
            m.shininess = c.shininess;
            break;
    }
    s.shading.specularGuard = c.specularGuard;
    return s;
}

}  // namespace phonglab
