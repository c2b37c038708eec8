// Mirroring model matrices: the winding reverses, and the objects are still lit from outside
// as the CPU reference lights them.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "gl/gl_fixture.h"
#include "image/png_io.h"
#include "render/instance_data.h"
#include "render/offscreen_target.h"
#include "render/render_image.h"
#include "scene/scene_flags.h"
#include "support/reference_check.h"

namespace phonglab {
namespace {

using test::compareWithReference;
using test::describe;
using test::withinSpine;

// --- Mirrored transforms -------------------------------------------------------------------

struct MirrorCase {
    std::string name;
    std::vector<std::string> flags;
};

void PrintTo(const MirrorCase& c, std::ostream* os) {
    *os << c.name;
}

class Mirrored : public test::GlTestWithParam<MirrorCase> {};

// A negative scale mirrors: the faces stay outward (front faces clockwise, face normals
// flipped) and are lit as the reference lights them.
TEST_P(Mirrored, ObjectsAreLitFromOutsideAsTheReferenceLightsThem) {
    std::vector<std::string> flags = {"--size", "240x180"};
    flags.insert(flags.end(), GetParam().flags.begin(), GetParam().flags.end());
    const Scene scene = sceneFromArgs(flags);
    ASSERT_TRUE(lightingFrame(scene).objects[0].mirrored);
    SceneRenderer renderer;
    const Image actual = renderImage(renderer, scene);
    const ReferenceImage expected = renderReference(scene);
    const auto c = compareWithReference(actual, expected);
    EXPECT_GT(c.object.pixels, 1500u) << describe(c);
    if (!withinSpine(c)) {
        ADD_FAILURE() << describe(c) << "; images in "
                      << test::writeArtifacts("mirrored-" + GetParam().name, actual,
                                              expected.color);
    }
}

const std::vector<std::string> kSquashedSphere = {
    "--mesh",      "sphere",   "--rotate", "30,1,1,0",    "--camera",
    "1.5,0.9,1.6", "--target", "0,0,0",    "--light-pos", "0.3,0.7,1.1"};

std::vector<std::string> sphereWith(std::vector<std::string> extra) {
    std::vector<std::string> f = kSquashedSphere;
    f.insert(f.end(), extra.begin(), extra.end());
    return f;
}

INSTANTIATE_TEST_SUITE_P(
    NegativeScales, Mirrored,
    ::testing::Values(
        MirrorCase{"cube_x", {"--scale", "-1,1,1"}},
        MirrorCase{"cube_xyz_gouraud", {"--scale", "-1,-1,-1", "--shading", "gouraud"}},
        MirrorCase{"cube_y_flat", {"--scale", "1,-1.3,1", "--shading", "flat"}},
        MirrorCase{"sphere_phong", sphereWith({"--scale", "-0.6,1.4,1.6"})},
        MirrorCase{"sphere_gouraud_view", sphereWith({"--scale", "0.6,-1.4,1.6", "--shading",
                                                      "gouraud", "--space", "view"})},
        MirrorCase{"sphere_flat", sphereWith({"--scale", "0.6,1.4,-1.6", "--shading", "flat"})},
        MirrorCase{"sphere_blinn_translated", sphereWith({"--scale", "-0.6,1.4,1.6", "--shading",
                                                          "blinn", "--translate", "0.1,0,-0.2"})}),
    [](const auto& p) { return p.param.name; });

class MirroredCube : public test::GlTest {};

// The cube is symmetric under x -> -x: mirrored, it is the same cube with the same outward
// normals, so the image is the same (the triangles' diagonals run the other way, which
// per-fragment lighting of flat faces does not see beyond rounding).
TEST_F(MirroredCube, LooksLikeTheCubeItMirrors) {
    // Phong, and flat shading, whose face normals come from the edges and must flip too.
    for (const char* shading : {"phong", "flat"}) {
        SceneRenderer renderer;
        const Image plain =
            renderImage(renderer, sceneFromArgs({"--size", "240x180", "--shading", shading}));
        const Image mirrored = renderImage(
            renderer,
            sceneFromArgs({"--size", "240x180", "--shading", shading, "--scale", "-1,1,1"}));
        const ImageDifference d = compareImages(plain, mirrored);
        EXPECT_LE(d.maxDiff, 1) << shading << " at " << d.worstX << "," << d.worstY;
        // Had the mirrored cube's faces been culled as back faces, or lit from inside, this
        // would be tens of steps.
        EXPECT_GT(d.pixels, 40000u);
    }
}

}  // namespace
}  // namespace phonglab
