// The slips' table: each one's name, what it means and the scene it draws.
#include "exercise/slips.h"

#include <cmath>
#include <optional>
#include <utility>

#include <glm/trigonometric.hpp>

#include "reference/reference_renderer.h"

namespace phonglab {

namespace {

// How far inside the inner cut-off an inside-out hard edge's outer one is, degrees: so little
// that the reference takes it for a hard edge (its cosines within kNearlyHardCone, whatever the
// angle: the cosine's slope is at most 1 a radian).
constexpr float kInvertedHardEdgeDegrees = 2e-4f;
static_assert(kInvertedHardEdgeDegrees * 3.1415927f / 180.0f < kNearlyHardCone);

// The light of that kind a slip is of: the first such (Multiple lights has one of each but the
// point lights), else light 0.
Light& lightOf(Scene& s, LightKind kind) {
    for (Light& l : s.lights) {
        if (l.kind == kind) return l;
    }
    return s.lights.at(0);
}
// What an attenuation slip changes: every point light (the learner's one CalcPointLight),
// else light 0 (Light casters' one light).
template <class Change>
void eachAttenuated(Scene& s, Change change) {
    bool any = false;
    for (Light& l : s.lights) {
        if (l.kind != LightKind::Point) continue;
        change(l);
        any = true;
    }
    if (!any) change(s.lights.at(0));
}

// A light the learner's sum leaves out: its terms dark, its light cube still drawn (phonglab
// draws that, in the light's colour).
void leaveOut(Light& l) {
    l.ambient = l.diffuse = l.specular = glm::vec3(0.0f);
}

// One term of a light shaded otherwise than its others, as two lights: the light without that
// term, and a copy with that term alone, changed (made a point light, where the cone's intensity
// is left off the term; its falloff taken away, where the attenuation is).
template <class Change>
void termApart(Scene& s, LightKind kind, std::optional<glm::vec3> Light::*term, Change change) {
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
        if (s.lights[i].kind != kind) continue;
        holdLight(s, i);
        Light& l = s.lights[i];
        Light alone = l;
        for (auto t : {&Light::ambient, &Light::diffuse, &Light::specular}) {
            if (!(l.*t)) l.*t = l.color;
            alone.*t = t == term ? l.*t : glm::vec3(0.0f);
        }
        l.*term = glm::vec3(0.0f);
        change(alone);
        s.lights.push_back(alone);
        return;
    }
}
void unconed(Light& l) {
    l.kind = LightKind::Point;
}
void unattenuated(Light& l) {
    l.attenuation = glm::vec3(1.0f, 0.0f, 0.0f);
}

const Slip kSlips[] = {
    {"material-terms-swapped",
     "material.ambient and material.diffuse exchanged (ambient = light.ambient * "
     "material.diffuse, diffuse = light.diffuse * (diff * material.ambient)): each term takes its "
     "own member of the material",
     [](Scene& s) {
         MaterialSpec& m = s.materials.at(0);
         std::swap(m.ambientColor, m.diffuseColor);
     }},
    {"light-terms-swapped",
     "light.ambient and light.diffuse exchanged (ambient = light.diffuse * material.ambient, "
     "diffuse = light.ambient * ...): each term takes its own member of the light",
     [](Scene& s) {
         Light& l = s.lights.at(0);
         std::swap(l.ambient, l.diffuse);
     }},
    {"shininess-not-times-128",
     "the exponent is the table's shininess as it is (0.6 for emerald), not times 128 (76.8) as "
     "the chapter says: phonglab sets material.shininess to the product, use it as it is",
     [](Scene& s) { s.materials.at(0).shininess /= 128.0f; }},
    {"maps-swapped",
     "each map read through the other's sampler (texture(material.specular, ...) for the "
     "diffuse colour): the diffuse map is material.diffuse, at unit 0, the specular map "
     "material.specular, at unit 1",
     [](Scene& s) {
         std::swap(s.materials.at(0).map(MapSlot::Diffuse),
                   s.materials.at(0).map(MapSlot::Specular));
     }},
    {"specular-map-unused",
     "the specular term without the specular map's texel (light.specular * spec): the wood "
     "shines as the steel does; multiply by texture(material.specular, TexCoords).rgb",
     [](Scene& s) {
         MaterialSpec& m = s.materials.at(0);
         m.map(MapSlot::Specular).clear();
         m.specularColor = glm::vec3(1.0f);
     }},
    {"specular-map-not-inverted",
     "the specular map used as it is: exercise 1 inverts it, vec3(1.0) - texture(material."
     "specular, TexCoords).rgb, so the wood shines and the steel does not",
     [](Scene& s) { s.materials.at(0).map(MapSlot::Specular) = "builtin:crate-specular"; }},
    {"specular-map-one-channel",
     "one channel of the coloured specular map for all three (.r): use its .rgb, each channel "
     "its own",
     [](Scene& s) {
         s.materials.at(0).map(MapSlot::Specular) = "builtin:crate-specular-colour-red";
     }},
    {"light-left-in-world-space",
     "FragPos and Normal in view space but LightPos left in world space (lightPos as it is): "
     "exercise 3's light must be moved to view space too, LightPos = vec3(view * vec4(lightPos, "
     "1.0))",
     [](Scene& s) {
         // mixed-spaces (the surface in view space, the light's world coordinates as they are,
         // its cube where it is), with the viewer at view space's origin, where the exercise
         // puts it: a viewer at (0, 0, 0) is not carried by the view under mixed-spaces.
         s.shading.mistake = Mistake::MixedSpaces;
         s.viewer = glm::vec3(0.0f);
     }},
    {"direction-not-negated",
     "light.direction used as the direction to the light: it is the direction the light shines "
     "in, from the light; the direction to it is normalize(-light.direction)",
     [](Scene& s) {
         Light& l = lightOf(s, LightKind::Directional);
         l.direction = -l.direction;
     }},
    {"spot-direction-not-negated",
     "theta from light.direction as it is (dot(lightDir, normalize(light.direction))): the "
     "spot's direction points from the light, lightDir to it; compare lightDir with "
     "normalize(-light.direction)",
     [](Scene& s) {
         // The flashlight follows the camera: held where it is, shining back.
         for (std::size_t i = 0; i < s.lights.size(); ++i) {
             if (s.lights[i].kind != LightKind::Spot) continue;
             holdLight(s, i);
             s.lights[i].direction = -s.lights[i].direction;
             return;
         }
     }},
    {"cutoff-wrong-sign",
     "theta compared the wrong way (theta < light.cutOff): theta is a cosine, larger nearer the "
     "spot's axis, so inside the cone is theta > light.cutOff; as written the light falls "
     "outside the cone and the ambient alone inside",
     [](Scene& s) {
         // The cone turned inside out: an outer cut-off a hair inside the inner one makes the
         // intensity 1 outside the cone and 0 inside (a ramp of under 1e-6 in the cosine: as hard).
         Light& l = lightOf(s, LightKind::Spot);
         l.cutoffDegrees = {l.cutoffDegrees.x + kInvertedHardEdgeDegrees, l.cutoffDegrees.x};
     }},
    {"cutoff-as-angle",
     "theta the angle (acos(dot(...))) where light.cutOff is its cosine: theta > light.cutOff "
     "is then the angle past 0.976 radians, the light outside a cone of 56 degrees; compare "
     "the cosine, dot(lightDir, normalize(-light.direction)), with light.cutOff",
     [](Scene& s) {
         // An angle over cos(12.5 degrees) radians: the cone inside out at that angle.
         Light& l = lightOf(s, LightKind::Spot);
         const float at = glm::degrees(std::cos(glm::radians(l.cutoffDegrees.x)));
         l.cutoffDegrees = {at + kInvertedHardEdgeDegrees, at};
     }},
    {"epsilon-swapped",
     "epsilon with the cut-offs swapped (light.outerCutOff - light.cutOff): the intensity is 0 "
     "inside the cone and grows outside it; epsilon = light.cutOff - light.outerCutOff",
     [](Scene& s) {
         // clamp((theta - cos o) / (cos o - cos i)) is the soft cone's formula with its outer
         // cut-off o and an inner one whose cosine is 2 cos o - cos i: 0 at o, 1 beyond it.
         Light& l = lightOf(s, LightKind::Spot);
         const float cosInner = std::cos(glm::radians(l.cutoffDegrees.x));
         const float cosOuter = std::cos(glm::radians(l.cutoffDegrees.y));
         const float inner = glm::degrees(std::acos(2.0f * cosOuter - cosInner));
         l.cutoffDegrees = {inner, l.cutoffDegrees.y};
     }},
    {"attenuation-missing",
     "no attenuation: each term is to be multiplied by 1.0 / (light.constant + light.linear * "
     "distance + light.quadratic * (distance * distance)), distance the length of "
     "light.position - FragPos",
     [](Scene& s) {
         eachAttenuated(s, [](Light& l) { l.attenuation = glm::vec3(1.0f, 0.0f, 0.0f); });
     }},
    {"attenuation-not-squared",
     "the distance not squared in the attenuation (light.quadratic * distance): the quadratic "
     "term is light.quadratic * (distance * distance)",
     [](Scene& s) {
         // 1 / (c + l d + q d) is the chapter's formula with a linear term of l + q.
         eachAttenuated(s, [](Light& l) {
             glm::vec3& a = l.attenuation;
             a = glm::vec3(a.x, a.y + a.z, 0.0f);
         });
     }},
    {"ambient-not-attenuated",
     "the ambient term not multiplied by the attenuation: all three of a point light's terms "
     "are (ambient *= attenuation too); only 5.3's hard-edged flashlight leaves its ambient as "
     "it is",
     [](Scene& s) {
         for (Light& l : s.lights) {
             if (l.kind != LightKind::Directional && l.ambientFalloff == AmbientFalloff::Attenuated)
                 l.ambientFalloff = AmbientFalloff::None;
         }
     }},
    {"intensity-off-diffuse",
     "the diffuse term not times the cone's intensity (diffuse *= intensity is missing): it "
     "lights beyond the cone's edge as a point light would",
     [](Scene& s) { termApart(s, LightKind::Spot, &Light::diffuse, unconed); }},
    {"intensity-off-specular",
     "the specular term not times the cone's intensity (specular *= intensity is missing): "
     "highlights beyond the cone's edge",
     [](Scene& s) { termApart(s, LightKind::Spot, &Light::specular, unconed); }},
    {"attenuation-off-diffuse",
     "the diffuse term not times the attenuation (diffuse *= attenuation is missing): it does "
     "not fade with distance as the others do",
     [](Scene& s) { termApart(s, LightKind::Point, &Light::diffuse, unattenuated); }},
    {"attenuation-off-specular",
     "the specular term not times the attenuation (specular *= attenuation is missing): it "
     "does not fade with distance as the others do",
     [](Scene& s) { termApart(s, LightKind::Point, &Light::specular, unattenuated); }},
    {"point-light-left-out",
     "the last point light is not in the sum: the loop runs to NR_POINT_LIGHTS (4, i < "
     "NR_POINT_LIGHTS), each pointLights[i] through CalcPointLight, and adds each one's colour "
     "to the result (result +=, not =)",
     [](Scene& s) {
         for (std::size_t i = s.lights.size(); i-- > 0;) {
             if (s.lights[i].kind != LightKind::Point) continue;
             leaveOut(s.lights[i]);
             return;
         }
     }},
    {"spot-light-left-out",
     "the flashlight is not in the sum: add CalcSpotLight(spotLight, norm, FragPos, viewDir) "
     "to the result after the point lights",
     [](Scene& s) {
         for (Light& l : s.lights) {
             if (l.kind == LightKind::Spot) leaveOut(l);
         }
     }},
    {"spot-ambient-not-coned",
     "the spot's ambient term not times its intensity: Multiple lights multiplies all three "
     "of the spot's terms by attenuation * intensity (ambient *= attenuation * intensity)",
     [](Scene& s) {
         for (Light& l : s.lights) {
             if (l.ambientFalloff == AmbientFalloff::AttenuatedAndCone) {
                 l.ambientFalloff = AmbientFalloff::Attenuated;
             }
         }
     }},
    {"emission-not-added",
     "the emission map's texel is not in the colour (sampled and never added, or not sampled): "
     "add texture(material.emission, TexCoords).rgb to the result",
     [](Scene& s) { s.materials.at(0).map(MapSlot::Emission).clear(); }},
};

}  // namespace

std::span<const Slip> slips() {
    return kSlips;
}

const Slip* slipNamed(std::string_view name) {
    for (const Slip& s : kSlips) {
        if (s.name == name) return &s;
    }
    return nullptr;
}

}  // namespace phonglab
