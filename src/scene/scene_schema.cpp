// The tables of every scene, light, material and object parameter.
#include "scene/scene_schema.h"

#include "scene/material_table.h"

namespace phonglab {

namespace {

// The limits, each written once.
constexpr double kMaxCoordinate = 1.0e4;
constexpr double kMaxSide = 16384;
constexpr double kMaxLightColor = 10.0;  // over-bright lights are allowed, to a point
constexpr double kMaxStrength = 10.0;
constexpr double kMaxShininess = 4096.0;
constexpr double kMinScale = 1.0e-3;
constexpr double kMaxScale = 1.0e3;
constexpr double kMaxTime = 1.0e7;  // seconds; beyond this float time loses the path
constexpr double kMaxAttenuation = 1.0e3;
constexpr double kMaxDegrees = 36000.0;  // a hundred turns
constexpr double kMaxIndex = 1 << 30;

constexpr double kMaxCreaseDegrees = 180.0;

constexpr unsigned kPositioned = lightKindMask([](LightKindTraits t) { return t.positioned; });
constexpr unsigned kAimed = lightKindMask([](LightKindTraits t) { return t.aimed; });
constexpr unsigned kSpotOnly = lightKindMask([](LightKindTraits t) { return t.cone; });

ParamSpec spec(std::string_view key, std::string_view flag, ValueType type, double lo, double hi,
               std::string_view help, Widget widget = Widget::None, float panelLo = 0.0f,
               float panelHi = 0.0f) {
    ParamSpec s;
    s.key = key;
    s.flag = flag;
    s.type = type;
    s.lo = lo;
    s.hi = hi;
    s.help = help;
    s.widget = widget;
    s.panelLo = panelLo;
    s.panelHi = panelHi;
    switch (type) {
        case ValueType::Color:
            s.shape = "R,G,B";
            break;
        case ValueType::Vec3:
            s.shape = "X,Y,Z";
            break;
        case ValueType::Cutoff:
            s.shape = "INNER,OUTER";
            break;
        case ValueType::Size:
            s.shape = "WxH";
            break;
        case ValueType::Rotation:
            s.shape = "DEG,AX,AY,AZ";
            break;
        case ValueType::Switch:
            s.shape = "on|off";
            break;
        case ValueType::Index:
            s.shape = "N";
            break;
        case ValueType::Mesh:
            s.shape = "MESH";
            break;
        case ValueType::MapFile:
            s.shape = "MAP";
            break;
        case ValueType::Counts:
            s.shape = "NX,NY,NZ";
            break;
        case ValueType::OptionalPoint:
            s.shape = "X,Y,Z|camera";
            break;
        case ValueType::OptionalColor:
            s.shape = "R,G,B|color";
            break;
        case ValueType::StrengthOrColor:
            s.shape = "F|R,G,B";
            break;
        default:
            s.shape = "F";
    }
    return s;
}

ParamSpec choice(std::string_view key, std::string_view flag,
                 std::span<const std::string_view> names, std::string_view help) {
    ParamSpec s = spec(key, flag, ValueType::Choice, 0, 0, help, Widget::Radio);
    s.choices = names;
    s.shape = "NAME";
    return s;
}

// Sizes in [lo, hi] of either sign: a negative scale mirrors.
ParamSpec eitherSign(ParamSpec s) {
    s.eitherSign = true;
    return s;
}

// A choice with too many names for radio buttons.
ParamSpec combo(ParamSpec s) {
    s.widget = Widget::Combo;
    return s;
}

ParamSpec openLow(ParamSpec s) {
    s.openLow = true;
    return s;
}
// A rotation: its angle within kMaxDegrees either way, its axis a non-zero vector in [lo, hi].
ParamSpec rotation(ParamSpec s) {
    s.maxDegrees = kMaxDegrees;
    s.nonZero = true;
    return s;
}
// A light_fields.h row's check when all-zero is allowed.
ParamSpec plain(ParamSpec s) {
    return s;
}

ParamSpec nonZero(ParamSpec s) {
    s.nonZero = true;
    return s;
}

}  // namespace

std::span<const Param<Scene>> sceneParams() {
    static const Param<Scene> table[] = {
        {spec("size", "--size", ValueType::Size, 1, kMaxSide, "image size in pixels"),
         [](Scene& s) -> ValueRef {
             return SizeRef{&s.width, &s.height};
         }},
        {spec("background", "--background", ValueType::Color, 0, 1, "background colour",
              Widget::Color),
         [](Scene& s) -> ValueRef { return &s.background; }},
        {spec("time", "--time", ValueType::OptionalNumber, -kMaxTime, kMaxTime,
              "seconds on exercise 1's path: light 0 (point or spot) at (1 + 2 sin T, sin(T/2), "
              "its z); none: the light stays where it is"),
         [](Scene& s) -> ValueRef { return &s.time; }},
        {spec("light_color_animation", "--light-color-animation", ValueType::Switch, 0, 0,
              "the Materials chapter's light: light 0's colour (sin 2t, sin 0.7t, sin 1.3t) at "
              "--color-time t, its diffuse half of it, its ambient a fifth of the diffuse, its "
              "specular 1",
              Widget::Checkbox),
         [](Scene& s) -> ValueRef { return &s.lightColorAnimation; }},
        {spec("color_time", "--color-time", ValueType::Number, -kMaxTime, kMaxTime,
              "seconds on the light's colour animation (--light-color-animation)", Widget::Drag),
         [](Scene& s) -> ValueRef { return &s.colorTime; }},
        {spec("light_cubes", "--light-cubes", ValueType::Switch, 0, 0,
              "draw a small cube in the light's colour at each point and spot light",
              Widget::Checkbox),
         [](Scene& s) -> ValueRef { return &s.lightCubes; }},
        {spec("light_path", "--light-path", ValueType::Switch, 0, 0,
              "draw exercise 1's path of light 0 (1 + 2 sin T, sin(T/2), z) as a curve",
              Widget::Checkbox),
         [](Scene& s) -> ValueRef { return &s.lightPath; }},
        {spec("edges", "--edges", ValueType::Switch, 0, 0,
              "draw the triangles' edges over the shaded surface, so that Gouraud's seam can be "
              "seen on the diagonal",
              Widget::Checkbox),
         [](Scene& s) -> ValueRef { return &s.edges; }},
        {spec("grid", "--grid", ValueType::Counts, 1, static_cast<double>(kMaxObjects),
              "object 0 as a grid of NX*NY*NZ copies centred on its translation, each turned and "
              "tinted its own way (the same every run)"),
         [](Scene& s) -> ValueRef { return &s.grid; }},
        {openLow(spec("spacing", "--spacing", ValueType::Number, 0, kMaxCoordinate,
                      "the distance between neighbouring copies of the grid", Widget::None, 0.5f,
                      8.0f)),
         [](Scene& s) -> ValueRef { return &s.spacing; }},
        {spec("position", "--camera", ValueType::Vec3, -kMaxCoordinate, kMaxCoordinate,
              "camera position", Widget::Drag),
         [](Scene& s) -> ValueRef { return &s.camera.position; }, "camera"},
        {spec("target", "--target", ValueType::Vec3, -kMaxCoordinate, kMaxCoordinate,
              "point the camera looks at", Widget::Drag),
         [](Scene& s) -> ValueRef { return &s.camera.target; }, "camera"},
        {spec("fov", "--fov", ValueType::Number, 0.01, 179.99, "vertical field of view, degrees",
              Widget::Slider, 1.0f, 90.0f),
         [](Scene& s) -> ValueRef { return &s.camera.fovDegrees; }, "camera"},
        {spec("far", "--far", ValueType::Number, 1, 1e6,
              "the far plane's distance: nothing farther from the camera is drawn (a big grid "
              "needs more than the default)"),
         [](Scene& s) -> ValueRef { return &s.camera.farPlane; }, "camera"},
        {spec("viewer", "--viewer", ValueType::OptionalPoint, -kMaxCoordinate, kMaxCoordinate,
              "where the lighting's V points (the shader's viewPos): camera, or a point the "
              "camera is seen from elsewhere than (the lab's side view of the arrows)"),
         [](Scene& s) -> ValueRef { return &s.viewer; }, "camera"},
        {choice("evaluate", "--evaluate", kEvaluateNames,
                "where the lighting is computed: per fragment, or per vertex and interpolated "
                "(Gouraud)"),
         [](Scene& s) -> ValueRef { return choiceRef(s.shading.evaluate); }, "shading"},
        {choice("specular", "--specular-model", kSpecularModelNames,
                "specular term: phong (R.V) or blinn (N.H)"),
         [](Scene& s) -> ValueRef { return choiceRef(s.shading.specular); }, "shading"},
        {choice("normals", "--shading-normals", kNormalSourceNames,
                "the normal lit: the interpolated vertex normals, or each triangle's own (flat)"),
         [](Scene& s) -> ValueRef { return choiceRef(s.shading.normals); }, "shading"},
        {choice("space", "--space", kLightingSpaceNames, "lighting space (exercise 3)"),
         [](Scene& s) -> ValueRef { return choiceRef(s.shading.space); }, "shading"},
        {choice("model", "--lighting-model", kLightingModelNames,
                "the lighting function: the chapter's terms, or customLight of --custom FILE.glsl "
                "(docs/CUSTOM_LIGHTING.md; without --custom, the built-in copy of the chapter's)"),
         [](Scene& s) -> ValueRef { return choiceRef(s.shading.model); }, "shading"},
        {spec("specular_guard", "--specular-guard", ValueType::Switch, 0, 0,
              "on: no highlight where N.L <= 0; off: the chapter's exact formula",
              Widget::Checkbox),
         [](Scene& s) -> ValueRef { return &s.shading.specularGuard; }, "shading"},
        {spec("normal_matrix", "--normal-matrix", ValueType::Switch, 0, 0,
              "off transforms normals by mat3(model), the mistake the chapter warns about",
              Widget::Checkbox),
         [](Scene& s) -> ValueRef { return &s.shading.normalMatrix; }, "shading"},
        {combo(choice("view", "--view", kTermViewNames,
                      "what the image shows: the lit colour, one term (ambient, diffuse, "
                      "specular), light 0's N.L or specular base, the world normals, or where "
                      "the colour clips (magenta)")),
         [](Scene& s) -> ValueRef { return choiceRef(s.shading.view); }, "shading"},
        {combo(choice("mistake", "--mistake", kMistakeNames,
                      "one of the chapter's classic mistakes, made on purpose (none: the "
                      "chapter's equations)")),
         [](Scene& s) -> ValueRef { return choiceRef(s.shading.mistake); }, "shading"},
        {choice("gamma", "--gamma", kGammaNames,
                "the output's encoding: linear, the chapter's (the shader's colour is the "
                "pixel), or srgb (the exact sRGB curve on the final colour, as an sRGB "
                "framebuffer applies it: the objects, the light cubes and the background)"),
         [](Scene& s) -> ValueRef { return choiceRef(s.shading.gamma); }, "shading"},
        {choice("filter", "--filter", kTextureFilterNames,
                "how the lighting maps are sampled: nearest (the one texel under the pixel), "
                "linear (bilinear in the full-size map) or mipmap (trilinear: bilinear in the two "
                "mip levels nearest the pixel's footprint, blended; GL's usual choice)"),
         [](Scene& s) -> ValueRef { return choiceRef(s.mapFilter); }, "shading"},
    };
    return table;
}

std::span<const Param<Light>> lightParams() {
    static const Param<Light> table[] = {
        {choice("kind", "", kLightKindNames, "the light caster"),
         [](Light& l) -> ValueRef { return choiceRef(l.kind); }},
        {spec("position", "--light-pos", ValueType::Vec3, -kMaxCoordinate, kMaxCoordinate,
              "position", Widget::Drag),
         [](Light& l) -> ValueRef { return &l.position; },
         {},
         kPositioned},
        {nonZero(spec("direction", "", ValueType::Vec3, -kMaxCoordinate, kMaxCoordinate,
                      "the direction the light shines in", Widget::Drag)),
         [](Light& l) -> ValueRef { return &l.direction; },
         {},
         kAimed},
#define PHONGLAB_LIGHT_PARAM(name, type, init, flag, valueType, lo, hi, widget, panelLo, panelHi,  \
                             kinds, help, checked)                                                 \
    {checked(                                                                                      \
         spec(#name, flag, ValueType::valueType, lo, hi, help, Widget::widget, panelLo, panelHi)), \
     [](Light& l) -> ValueRef { return &l.name; },                                                 \
     {},                                                                                           \
     kinds},
        PHONGLAB_LIGHT_FIELDS(PHONGLAB_LIGHT_PARAM)  // color, attenuation, ...
        {spec("ambient", "", ValueType::OptionalColor, 0, kMaxLightColor,
              "the ambient term's own colour (the Materials chapter's light.ambient); color: "
              "the light's one colour",
              Widget::Color),
         [](Light& l) -> ValueRef { return &l.ambient; }},
        {spec("diffuse", "", ValueType::OptionalColor, 0, kMaxLightColor,
              "the diffuse term's own colour (light.diffuse); color: the light's one colour",
              Widget::Color),
         [](Light& l) -> ValueRef { return &l.diffuse; }},
        {spec("specular", "", ValueType::OptionalColor, 0, kMaxLightColor,
              "the specular term's own colour (light.specular); color: the light's one colour",
              Widget::Color),
         [](Light& l) -> ValueRef { return &l.specular; }},
        {combo(choice(
             "ambient-falloff", "", kAmbientFalloffNames,
             "what dims the ambient term: attenuated (the attenuation, as the others; Light "
             "casters' point light and soft spot), none (the hard spot of 5.3: the same "
             "inside and outside the cone) or attenuated-and-cone (Multiple lights' spot: the "
             "attenuation and the cone's intensity)")),
         [](Light& l) -> ValueRef { return choiceRef(l.ambientFalloff); },
         {},
         kPositioned},
        {spec("follow-camera", "", ValueType::Switch, 0, 0,
              "on: the light is at the camera and shines where it looks (Light casters' "
              "flashlight; its position and direction are then not read)",
              Widget::Checkbox),
         [](Light& l) -> ValueRef { return &l.followCamera; },
         {},
         kPositioned},
        {spec("cutoff", "", ValueType::Cutoff, 0, 90,
              "the cone's inner and outer angles, degrees: full light inside the inner, none "
              "outside the outer",
              Widget::Drag),
         [](Light& l) -> ValueRef { return &l.cutoffDegrees; },
         {},
         kSpotOnly},
    };
    return table;
}
#undef PHONGLAB_LIGHT_PARAM

std::span<const Param<MaterialSpec>> materialParams() {
    static const Param<MaterialSpec> table[] = {
        {spec("color", "--object-color", ValueType::Color, 0, 1, "colour", Widget::Color),
         [](MaterialSpec& m) -> ValueRef { return &m.color; }},
        {spec("ambient", "--ambient", ValueType::StrengthOrColor, 0, kMaxStrength,
              "ambient strength (times the colour), or the ambient term's own colour (the "
              "Materials chapter's material.ambient)",
              Widget::Slider, 0.0f, 2.0f),
         [](MaterialSpec& m) -> ValueRef {
             return StrengthOrColorRef{&m.ambient, &m.ambientColor};
         }},
        {spec("diffuse", "--diffuse", ValueType::StrengthOrColor, 0, kMaxStrength,
              "diffuse strength, or the diffuse term's own colour (material.diffuse)",
              Widget::Slider, 0.0f, 2.0f),
         [](MaterialSpec& m) -> ValueRef {
             return StrengthOrColorRef{&m.diffuse, &m.diffuseColor};
         }},
        {spec("specular", "--specular", ValueType::StrengthOrColor, 0, kMaxStrength,
              "specular strength, or the specular term's own colour (material.specular)",
              Widget::Slider, 0.0f, 2.0f),
         [](MaterialSpec& m) -> ValueRef {
             return StrengthOrColorRef{&m.specular, &m.specularColor};
         }},
#define PHONGLAB_MATERIAL_PARAM(name, type, init, flag, valueType, lo, hi, widget, panelLo,        \
                                panelHi, help, checked)                                            \
    {checked(                                                                                      \
         spec(#name, flag, ValueType::valueType, lo, hi, help, Widget::widget, panelLo, panelHi)), \
     [](MaterialSpec& m) -> ValueRef { return &m.name; }},
        PHONGLAB_MATERIAL_FIELDS(PHONGLAB_MATERIAL_PARAM)  // shininess, ...
        {spec("diffuse-map", "--diffuse-map", ValueType::MapFile, 0, 0,
              "material.diffuse (the Lighting maps chapter's): a map whose texel is the ambient "
              "and diffuse terms' colour (their strengths stay); in a scene file, relative to "
              "it"),
         [](MaterialSpec& m) -> ValueRef { return &m.map(MapSlot::Diffuse); }},
        {spec("specular-map", "--specular-map", ValueType::MapFile, 0, 0,
              "material.specular: a map whose texel is the specular term's colour"),
         [](MaterialSpec& m) -> ValueRef { return &m.map(MapSlot::Specular); }},
        {spec("emission-map", "--emission-map", ValueType::MapFile, 0, 0,
              "material.emission: a map whose texel is added to the lit colour, lit or not"),
         [](MaterialSpec& m) -> ValueRef { return &m.map(MapSlot::Emission); }},
    };
    return table;
}
#undef PHONGLAB_MATERIAL_PARAM

const ParamSpec& tableMaterialSpec() {
    static const ParamSpec spec =
        combo(choice("material", "--material", kMaterialTableNames,
                     "material 0 from the Materials chapter's table (SGI's teapots): its ambient, "
                     "diffuse and specular colours and its shininess (the table's times 128), "
                     "under the other flags"));
    return spec;
}

std::span<const Param<Object>> objectParams() {
    static const Param<Object> table[] = {
        {spec("mesh", "--mesh", ValueType::Mesh, 0, 0,
              "mesh: the chapter's cube, a sphere (smooth normals: shows the normal matrix), a "
              "torus or a plane, each optionally with a density (exercise 4: how many vertices "
              "until Gouraud looks like Phong?), or an OBJ file (a regular file of up to 512 MiB "
              "and "
              "20 million faces; in a scene file, relative to it)"),
         [](Object& o) -> ValueRef { return &o.mesh; }},
        {choice("normals", "--normals", kMeshNormalsNames,
                "where the mesh's vertex normals come from: auto (the shape's own; a file's where "
                "every face has them, else smooth), file (its own), flat (each triangle's) or "
                "smooth (averaged, split at the crease angle)"),
         [](Object& o) -> ValueRef { return choiceRef(o.mesh.normals); }},
        {spec("crease", "--crease", ValueType::Number, 0, kMaxCreaseDegrees,
              "smooth normals: faces meeting at more than this angle (degrees) keep their edge, "
              "so that a box stays a box",
              Widget::Slider, 0.0f, 180.0f),
         [](Object& o) -> ValueRef { return &o.mesh.creaseDegrees; }},
        {spec("fit", "--fit", ValueType::Switch, 0, 0,
              "an OBJ file's mesh is centred and scaled to fit the unit cube, as viewers do"),
         [](Object& o) -> ValueRef { return &o.mesh.fit; }},
        {spec("material", "", ValueType::Index, 0, kMaxIndex, "index into the materials"),
         [](Object& o) -> ValueRef { return &o.material; }},
        {spec("translate", "--translate", ValueType::Vec3, -kMaxCoordinate, kMaxCoordinate,
              "translation", Widget::Drag),
         [](Object& o) -> ValueRef { return &o.translate; }},
        {rotation(spec("rotate", "--rotate", ValueType::Rotation, -kMaxCoordinate, kMaxCoordinate,
                       "rotation: degrees about an axis", Widget::Drag, -180.0f, 180.0f)),
         [](Object& o) -> ValueRef { return &o.rotate; }},
        {eitherSign(spec("scale", "--scale", ValueType::Vec3, kMinScale, kMaxScale,
                         "scale; a negative component mirrors", Widget::Drag)),
         [](Object& o) -> ValueRef { return &o.scale; }},
    };
    return table;
}

}  // namespace phonglab
