// Many objects: the instanced path (batched, culled, occluded, ordered) draws what the chapter's
// naive path draws and what the CPU reference sees.
#include <gtest/gtest.h>

#include "gl/gl_fixture.h"
#include "render/render_image.h"
#include "render/scene_renderer.h"
#include "scene/scene_flags.h"
#include "support/reference_check.h"

namespace phonglab {
namespace {

using test::compareWithReference;
using test::describe;
using test::ReferenceComparison;
using test::withinSpine;

struct ManyCase {
    std::string name;
    std::vector<std::string> flags;
};
void PrintTo(const ManyCase& c, std::ostream* os) {
    *os << c.name;
}

// Views where culling and ordering matter: the whole grid, inside it (most objects outside the
// frustum), mirrored copies, several meshes and materials, per-vertex and flat shading, edges.
const std::vector<ManyCase> kCases = {
    {"overview",
     {"--size", "320x240", "--grid", "12,8,8", "--camera", "14,10,30", "--target", "0,0,0"}},
    {"inside",
     {"--size", "320x240", "--grid", "12,8,8", "--camera", "1,0.3,4", "--target", "0.5,-0.5,-20"}},
    {"mirrored",
     {"--size", "320x240", "--grid", "6,4,4", "--scale", "-1,1,1", "--camera", "6,5,14", "--target",
      "0,0,0"}},
    {"spheres_gouraud",
     {"--size", "320x240", "--grid", "6,5,4", "--mesh", "sphere", "--shading", "gouraud",
      "--camera", "6,5,12", "--target", "0,0,0"}},
    {"flat_view_space",
     {"--size", "320x240", "--grid", "5,5,5", "--shading", "flat", "--space", "view", "--camera",
      "5,6,12", "--target", "0,0,0"}},
    {"edges",
     {"--size", "320x240", "--grid", "4,4,4", "--edges", "on", "--camera", "4,5,10", "--target",
      "0,0,0"}},
    {"tori_spacing",
     {"--size", "320x240", "--grid", "5,4,3", "--spacing", "1.2", "--mesh", "torus", "--camera",
      "3,4,8", "--target", "0,0,0"}},
};

class ManyObjects : public test::GlTestWithParam<ManyCase> {};

Image render(const Scene& scene, RenderPath path, bool occlusion = true) {
    RendererOptions o;
    o.path = path;
    o.occlusionCulling = occlusion;
    SceneRenderer renderer(ShaderLibrary::fromEnvironment(), o);
    return renderImage(renderer, scene);
}

TEST_P(ManyObjects, TheInstancedPathDrawsWhatTheNaivePathDraws) {
    const Scene scene = sceneFromArgs(GetParam().flags);
    const Image instanced = render(scene, RenderPath::Instanced);
    const Image naive = render(scene, RenderPath::Naive);
    const ImageDifference d = compareImages(instanced, naive);
    if (d.maxDiff > 1) test::writeArtifacts("many-" + GetParam().name, instanced, naive);
    // The same triangles with the same lighting: only the normal matrix differs, inverse() in
    // the shader against the CPU's, by a rounding step on a few pixels. A culled, occluded or
    // misordered object would change whole objects by tens of steps.
    EXPECT_LE(d.maxDiff, 1) << "at " << d.worstX << "," << d.worstY;
    EXPECT_LT(d.worstMean(), 0.01);
    // Not two blank images.
    EXPECT_GT(
        compareImages(instanced, Image(instanced.width(), instanced.height(), instanced.at(0, 0)))
            .maxDiff,
        60);
}

TEST_P(ManyObjects, OcclusionCullingChangesNoPixel) {
    const Scene scene = sceneFromArgs(GetParam().flags);
    const Image with = render(scene, RenderPath::Instanced, true);
    const Image without = render(scene, RenderPath::Instanced, false);
    const ImageDifference d = compareImages(with, without);
    if (d.maxDiff > 0) test::writeArtifacts("occlusion-" + GetParam().name, with, without);
    // Only the objects left out differ, and those are wholly hidden: exactly the same image.
    EXPECT_EQ(d.maxDiff, 0) << "at " << d.worstX << "," << d.worstY;
}

INSTANTIATE_TEST_SUITE_P(Grids, ManyObjects, ::testing::ValuesIn(kCases),
                         [](const auto& p) { return p.param.name; });

// The same views against the CPU reference, but for edges, which the reference does not draw.
class ManyObjectsReference : public test::GlTestWithParam<ManyCase> {};

std::vector<ManyCase> referenceCases() {
    std::vector<ManyCase> out;
    for (const ManyCase& c : kCases) {
        if (!sceneFromArgs(c.flags).edges) out.push_back(c);
    }
    return out;
}

TEST_P(ManyObjectsReference, TheGridMatchesTheCpuReference) {
    const Scene scene = sceneFromArgs(GetParam().flags);
    const Image gl = render(scene, RenderPath::Instanced);
    const ReferenceComparison c = compareWithReference(gl, ReferenceRenderer(scene).render());
    EXPECT_TRUE(withinSpine(c)) << GetParam().name << ": " << describe(c);
}

INSTANTIATE_TEST_SUITE_P(Grids, ManyObjectsReference, ::testing::ValuesIn(referenceCases()),
                         [](const auto& p) { return p.param.name; });

class ManyObjectsStats : public test::GlTest {};

DrawStats statsOf(const Scene& scene, RenderPath path = RenderPath::Instanced) {
    RendererOptions o;
    o.path = path;
    SceneRenderer renderer(ShaderLibrary::fromEnvironment(), o);
    (void)renderImage(renderer, scene);
    return renderer.lastDrawStats();
}
DrawStats statsOf(const std::vector<std::string>& flags, RenderPath path = RenderPath::Instanced) {
    return statsOf(sceneFromArgs(flags), path);
}

TEST_F(ManyObjectsStats, ObjectsThatShareAMeshAreOneDraw) {
    const DrawStats s = statsOf(kCases[0].flags);
    EXPECT_EQ(s.objects, 12u * 8u * 8u);
    EXPECT_EQ(s.drawCalls, 1u);
    EXPECT_EQ(statsOf(kCases[0].flags, RenderPath::Naive).drawCalls, 12u * 8u * 8u);
}

TEST_F(ManyObjectsStats, MirroredAndUnmirroredObjectsAreOneDrawEach) {
    // Objects 1 and 2 beside the grid of object 0, one of them mirrored: two windings, two
    // draws; a sphere among them is a third.
    Scene scene = sceneFromArgs({"--size", "160x120", "--grid", "3,3,3", "--camera", "4,4,12"});
    Object mirrored;
    mirrored.translate = {5, 0, 0};
    mirrored.scale = {-1, 1, 1};
    scene.objects.push_back(mirrored);
    mirrored.translate = {-5, 0, 0};
    scene.objects.push_back(mirrored);
    const DrawStats s = statsOf(scene);
    EXPECT_EQ(s.objects, 29u);
    EXPECT_EQ(s.drawCalls, 2u);
    Object sphere;
    sphere.mesh.shape = MeshShape::Sphere;
    sphere.translate = {0, 5, 0};
    scene.objects.push_back(sphere);
    EXPECT_EQ(statsOf(scene).drawCalls, 3u);
}

TEST_F(ManyObjectsStats, ObjectsOutsideTheViewAreNotDrawn) {
    const DrawStats inside = statsOf(kCases[1].flags);
    // Looking along the grid from inside it, most of it is behind or beside the camera.
    EXPECT_GT(inside.culled, inside.objects / 2);
    EXPECT_EQ(statsOf(kCases[1].flags, RenderPath::Naive).culled, 0u);
}

TEST_F(ManyObjectsStats, ObjectsBehindNearerOnesAreNotDrawn) {
    // The overview, big enough that the cubes cover whole cells of the occlusion buffer.
    const std::vector<std::string> flags = {"--size",   "960x720",  "--grid",   "10,10,10",
                                            "--camera", "16,12,34", "--target", "0,0,0"};
    const DrawStats overview = statsOf(flags);
    EXPECT_EQ(overview.culled, 0u);  // the whole grid is in view
    EXPECT_GT(overview.occluded, overview.objects / 10);
    // And still the naive path's image.
    const Scene scene = sceneFromArgs(flags);
    EXPECT_LE(compareImages(render(scene, RenderPath::Instanced), render(scene, RenderPath::Naive))
                  .maxDiff,
              1);
}

}  // namespace
}  // namespace phonglab
