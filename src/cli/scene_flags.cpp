// Scene flag validation: every value checked, every error one line.
#include "cli/scene_flags.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include <glm/geometric.hpp>

#include "cli/commands.h"
#include "cli/usage_error.h"
#include "cli/value_parsing.h"

namespace phonglab {

namespace {

std::string fmt(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

std::string range(double lo, double hi) {
    return "[" + fmt(lo) + ", " + fmt(hi) + "]";
}

class Reader {
  public:
    explicit Reader(const SceneFlags& f) : flags_(f) {}

    const std::string* text(const std::string& flag) const {
        const auto it = flags_.given.find(flag);
        return it == flags_.given.end() ? nullptr : &it->second;
    }

    void number(const std::string& flag, float& out, double lo, double hi, bool openLow = false) {
        const std::string* t = text(flag);
        if (t == nullptr) return;
        const auto v = parseFinite(*t);
        const std::string accepted =
            "a number in " + (openLow ? "(" + fmt(lo) + ", " + fmt(hi) + "]" : range(lo, hi));
        if (!v || *v > hi || *v < lo || (openLow && *v <= lo)) throw UsageError(flag, *t, accepted);
        out = static_cast<float>(*v);
    }

    void vec3(const std::string& flag, glm::vec3& out, double lo, double hi, const char* shape) {
        const std::string* t = text(flag);
        if (t == nullptr) return;
        const auto v = parseFiniteList(*t, 3);
        const std::string accepted = std::string(shape) + ", each a number in " + range(lo, hi);
        if (!v) throw UsageError(flag, *t, accepted);
        for (double c : *v) {
            if (c < lo || c > hi) throw UsageError(flag, *t, accepted);
        }
        out = glm::vec3(static_cast<float>((*v)[0]), static_cast<float>((*v)[1]),
                        static_cast<float>((*v)[2]));
    }

  private:
    const SceneFlags& flags_;
};

void declare(CLI::App& app, SceneFlags& flags, const std::string& name, const std::string& type,
             const std::string& help) {
    app.add_option_function<std::string>(
           name, [&flags, name](const std::string& v) { flags.given[name] = v; }, help)
        ->type_name(type)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // a repeated flag: last wins
}

}  // namespace

void addWholeNumberOption(CLI::App& cmd, const std::string& name, int& target, int lo, int hi,
                          const std::string& help) {
    cmd.add_option_function<std::string>(
           name,
           [&target, name, lo, hi](const std::string& v) {
               const auto n = parseWholeNumber(v, lo, hi);
               if (!n) {
                   throw UsageError(
                       name, v, "a whole number " + std::to_string(lo) + ".." + std::to_string(hi));
               }
               target = static_cast<int>(*n);
           },
           help)
        ->type_name("N");
}

void addSceneFlags(CLI::App& app, SceneFlags& flags) {
    using namespace limits;
    const std::string coord = "; each in " + range(-kMaxCoordinate, kMaxCoordinate) + ")";
    declare(app, flags, "--size", "WxH",
            "image size, each side 1.." + std::to_string(kMaxSide) + " (default 800x600)");
    declare(app, flags, "--camera", "X,Y,Z", "camera position (default 3.4,1.8,3.2" + coord);
    declare(app, flags, "--target", "X,Y,Z",
            "point the camera looks at (default 0.3,0.3,0.5" + coord);
    declare(app, flags, "--fov", "DEG", "vertical field of view, in (0, 180) (default 45)");
    declare(app, flags, "--light-pos", "X,Y,Z", "light position (default 1.2,1,2" + coord);
    declare(app, flags, "--light-color", "R,G,B",
            "light colour, each in " + range(0, kMaxLightColor) + " (default 1,1,1)");
    declare(app, flags, "--object-color", "R,G,B",
            "object colour, each in [0, 1] (default 1,0.5,0.31)");
    declare(app, flags, "--background", "R,G,B",
            "background colour, each in [0, 1] (default 0.1,0.1,0.1)");
    declare(app, flags, "--ambient", "F",
            "ambient strength in " + range(0, kMaxStrength) + " (default 0.5)");
    declare(app, flags, "--diffuse", "F",
            "diffuse strength in " + range(0, kMaxStrength) + " (default 1)");
    declare(app, flags, "--specular", "F",
            "specular strength in " + range(0, kMaxStrength) + " (default 0.5)");
    declare(app, flags, "--shininess", "F",
            "specular exponent in (0, " + fmt(kMaxShininess) + "] (default 32)");
    declare(app, flags, "--shading", "MODEL", "phong, gouraud, blinn or flat (default phong)");
    declare(app, flags, "--space", "SPACE", "lighting space: world or view (default world)");
    declare(app, flags, "--scale", "X,Y,Z",
            "object scale, each in " + range(kMinScale, kMaxScale) + " (default 1,1,1)");
    declare(app, flags, "--rotate", "DEG,AX,AY,AZ",
            "object rotation: degrees about a non-zero axis (default none)");
    declare(app, flags, "--translate", "X,Y,Z", "object translation (default 0,0,0" + coord);
    declare(app, flags, "--time", "T",
            "seconds on exercise 1's light path: the light at (1 + 2 sin T, sin(T/2), z of "
            "--light-pos) (default: no path)");
    declare(app, flags, "--mesh", "MESH",
            "the lit object: cube (the chapter's) or sphere (smooth normals) (default cube)");
    declare(app, flags, "--normal-matrix", "on|off",
            "off transforms normals by mat3(model), the mistake the chapter warns about "
            "(default on)");
    declare(app, flags, "--specular-guard", "on|off",
            "on: no highlight where N.L <= 0; off: the chapter's exact formula (default on)");
    app.add_flag("--no-light-cube", flags.noLightCube, "do not draw the light source's cube");
}

Scene buildScene(const SceneFlags& flags) {
    using namespace limits;
    Scene s;
    Reader r(flags);
    if (const std::string* t = r.text("--size")) {
        const auto size = parseSize(*t);
        if (!size || size->width < 1 || size->height < 1 || size->width > kMaxSide ||
            size->height > kMaxSide) {
            throw UsageError("--size", *t,
                             "WxH with each side a whole number 1.." + std::to_string(kMaxSide));
        }
        s.width = size->width;
        s.height = size->height;
    }
    r.vec3("--camera", s.camera.position, -kMaxCoordinate, kMaxCoordinate, "X,Y,Z");
    r.vec3("--target", s.camera.target, -kMaxCoordinate, kMaxCoordinate, "X,Y,Z");
    if (const std::string* t = r.text("--fov")) {
        const auto v = parseFinite(*t);
        if (!v || *v <= 0.0 || *v >= 180.0) {
            throw UsageError("--fov", *t, "degrees in (0, 180)");
        }
        s.camera.fovDegrees = static_cast<float>(*v);
    }
    r.vec3("--light-pos", s.light.position, -kMaxCoordinate, kMaxCoordinate, "X,Y,Z");
    r.vec3("--light-color", s.light.color, 0.0, kMaxLightColor, "R,G,B");
    r.vec3("--object-color", s.objectColor, 0.0, 1.0, "R,G,B");
    r.vec3("--background", s.background, 0.0, 1.0, "R,G,B");
    r.number("--ambient", s.phong.ambientStrength, 0.0, kMaxStrength);
    r.number("--diffuse", s.phong.diffuseStrength, 0.0, kMaxStrength);
    r.number("--specular", s.phong.specularStrength, 0.0, kMaxStrength);
    r.number("--shininess", s.phong.shininess, 0.0, kMaxShininess, /*openLow=*/true);
    if (const std::string* t = r.text("--shading")) {
        const auto m = parseShadingModel(*t);
        if (!m) throw UsageError("--shading", *t, "one of phong, gouraud, blinn, flat");
        s.shading = *m;
    }
    if (const std::string* t = r.text("--space")) {
        const auto sp = parseLightingSpace(*t);
        if (!sp) throw UsageError("--space", *t, "world or view");
        s.space = *sp;
    }
    r.vec3("--scale", s.object.scale, kMinScale, kMaxScale, "X,Y,Z");
    if (const std::string* t = r.text("--rotate")) {
        const auto v = parseFiniteList(*t, 4);
        const std::string accepted =
            "DEG,AX,AY,AZ: four numbers, an angle in [-36000, 36000] "
            "and an axis of non-zero length";
        if (!v || std::abs((*v)[0]) > 36000.0) throw UsageError("--rotate", *t, accepted);
        const glm::dvec3 axis((*v)[1], (*v)[2], (*v)[3]);
        if (!(glm::length(axis) > 1e-6) || !std::isfinite(glm::length(axis))) {
            throw UsageError("--rotate", *t, accepted);
        }
        s.object.rotateDegrees = static_cast<float>((*v)[0]);
        s.object.rotateAxis = glm::vec3(axis);
    }
    r.vec3("--translate", s.object.translate, -kMaxCoordinate, kMaxCoordinate, "X,Y,Z");
    if (const std::string* t = r.text("--time")) {
        const auto v = parseFinite(*t);
        if (!v || std::abs(*v) > kMaxTime) {
            throw UsageError("--time", *t, "seconds, a number in " + range(-kMaxTime, kMaxTime));
        }
        s.time = *v;
    }
    if (const std::string* t = r.text("--specular-guard")) {
        if (*t != "on" && *t != "off") throw UsageError("--specular-guard", *t, "on or off");
        s.phong.specularGuard = *t == "on";
    }
    if (const std::string* t = r.text("--mesh")) {
        const auto m = parseMeshKind(*t);
        if (!m) throw UsageError("--mesh", *t, "cube or sphere");
        s.mesh = *m;
    }
    if (const std::string* t = r.text("--normal-matrix")) {
        if (*t != "on" && *t != "off") throw UsageError("--normal-matrix", *t, "on or off");
        s.useNormalMatrix = *t == "on";
    }
    s.showLightCube = !flags.noLightCube;

    // lookAt needs a view direction that is neither zero nor parallel to up = (0, 1, 0).
    const glm::vec3 dir = s.camera.target - s.camera.position;
    if (glm::length(dir) < 1e-6f) {
        throw UsageError("--camera and --target must differ (both are " + fmt(s.camera.position.x) +
                         "," + fmt(s.camera.position.y) + "," + fmt(s.camera.position.z) + ")");
    }
    if (glm::length(glm::cross(glm::normalize(dir), s.camera.up)) < 1e-4f) {
        throw UsageError(
            "--camera and --target: the view direction must not be straight up or "
            "down, because up is (0, 1, 0)");
    }
    return s;
}

Scene sceneFromArgs(const std::vector<std::string>& args) {
    CLI::App app;
    SceneFlags flags;
    addSceneFlags(app, flags);
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them reversed
    app.parse(reversed);
    return buildScene(flags);
}

std::string renderCommandFor(const Scene& s, const std::string& output) {
    const Scene d;
    std::ostringstream out;
    // 9 significant digits give every float back exactly (max_digits10); time is a double.
    out.precision(9);
    out << "phonglab render -o " << output;
    auto v3 = [](const glm::vec3& v) {
        std::ostringstream t;
        t.precision(9);
        t << v.x << ',' << v.y << ',' << v.z;
        return t.str();
    };
    if (s.width != d.width || s.height != d.height) out << " --size " << s.width << 'x' << s.height;
    if (s.camera.position != d.camera.position) out << " --camera " << v3(s.camera.position);
    if (s.camera.target != d.camera.target) out << " --target " << v3(s.camera.target);
    if (s.camera.fovDegrees != d.camera.fovDegrees) out << " --fov " << s.camera.fovDegrees;
    if (s.light.position != d.light.position) out << " --light-pos " << v3(s.light.position);
    if (s.light.color != d.light.color) out << " --light-color " << v3(s.light.color);
    if (s.objectColor != d.objectColor) out << " --object-color " << v3(s.objectColor);
    if (s.background != d.background) out << " --background " << v3(s.background);
    if (s.phong.ambientStrength != d.phong.ambientStrength) {
        out << " --ambient " << s.phong.ambientStrength;
    }
    if (s.phong.diffuseStrength != d.phong.diffuseStrength) {
        out << " --diffuse " << s.phong.diffuseStrength;
    }
    if (s.phong.specularStrength != d.phong.specularStrength) {
        out << " --specular " << s.phong.specularStrength;
    }
    if (s.phong.shininess != d.phong.shininess) out << " --shininess " << s.phong.shininess;
    if (s.shading != d.shading) out << " --shading " << name(s.shading);
    if (s.space != d.space) out << " --space " << name(s.space);
    if (s.object.scale != d.object.scale) out << " --scale " << v3(s.object.scale);
    if (s.object.rotateDegrees != d.object.rotateDegrees) {
        out << " --rotate " << s.object.rotateDegrees << ',' << v3(s.object.rotateAxis);
    }
    if (s.object.translate != d.object.translate) out << " --translate " << v3(s.object.translate);
    if (s.time) out << " --time " << std::setprecision(17) << *s.time << std::setprecision(9);
    if (s.phong.specularGuard != d.phong.specularGuard) {
        out << " --specular-guard " << (s.phong.specularGuard ? "on" : "off");
    }
    if (s.mesh != d.mesh) out << " --mesh " << name(s.mesh);
    if (s.useNormalMatrix != d.useNormalMatrix) {
        out << " --normal-matrix " << (s.useNormalMatrix ? "on" : "off");
    }
    if (!s.showLightCube) out << " --no-light-cube";
    return out.str();
}

}  // namespace phonglab
