// Properties of the GL renderer that need no reference: spaces agree, culling changes nothing,
// the light cube shares the object's VBO, and the context is what it says.
#include <gtest/gtest.h>

#include "geometry/sphere.h"
#include "gl/gl_error.h"
#include "gl/gl_fixture.h"
#include "image/image_compare.h"
#include "render/render_image.h"
#include "support/reference_check.h"

namespace phonglab {
namespace {

// The chapter's cube data as printed (three faces wound clockwise), culled or not.
RendererOptions seedWinding(bool cull) {
    RendererOptions o;
    o.cullBackFaces = cull;
    o.useSeedWinding = true;
    return o;
}

Scene smallScene(ShadingModel m) {
    Scene s;
    s.width = 320;
    s.height = 240;
    s.camera.position = {3.4f, 1.8f, 3.2f};  // the chapter's view, which sees the three
    s.camera.target = {0.3f, 0.3f, 0.5f};    // faces it winds clockwise
    test::useShading(s, m);
    s.objects[0].scale = {0.6f, 1.4f, 1.6f};
    s.objects[0].rotate.degrees = 25.0f;
    s.objects[0].rotate.axis = {0.3f, 1.0f, 0.0f};
    s.lights[0].position = {1.0f, 1.2f, 1.6f};
    return s;
}

class RendererProperties : public test::GlTestWithParam<ShadingModel> {};

TEST_P(RendererProperties, WorldAndViewSpaceGiveTheSameImage) {
    Scene scene = smallScene(GetParam());
    SceneRenderer renderer;
    const Image world = renderImage(renderer, scene);
    scene.shading.space = LightingSpace::View;
    const Image view = renderImage(renderer, scene);
    // The geometry is identical (gl_Position does not depend on the space), so every pixel is
    // compared; only float rounding in the lighting vectors differs, one step at most.
    const ImageDifference d = compareImages(world, view);
    if (d.maxDiff > 1)
        test::writeArtifacts(
            std::string("spaces-") +
                std::string(kShadingShorthands[static_cast<std::size_t>(GetParam())].name),
            view, world);
    EXPECT_LE(d.maxDiff, 1) << "at " << d.worstX << "," << d.worstY;
    EXPECT_LT(d.worstMean(), 0.05);
    // And the image is not trivially equal because it is empty.
    const ImageDifference vsBackground =
        compareImages(world, Image(world.width(), world.height(), world.at(0, 0)));
    EXPECT_GT(vsBackground.maxDiff, 100);
}

TEST_P(RendererProperties, RewoundCubeWithCullingEqualsTheChaptersCubeWithout) {
    const Scene scene = smallScene(GetParam());
    SceneRenderer culled;  // rewound data, back faces culled: what phonglab draws
    const Image a = renderImage(culled, scene);
    SceneRenderer chapter(ShaderLibrary::fromEnvironment(), seedWinding(/*cull=*/false));
    const Image b = renderImage(chapter, scene);
    const ImageDifference d = compareImages(a, b);
    if (d.maxDiff > 1) {
        test::writeArtifacts(
            std::string("culling-") +
                std::string(kShadingShorthands[static_cast<std::size_t>(GetParam())].name),
            a, b);
    }
    // Swapping two vertices of a triangle changes only the order of the interpolation's sums:
    // at most one rounding step, on a few pixels of the three rewound faces (gouraud's colours
    // are interpolated: where a face's colour is flat and near a rounding boundary, more of its
    // pixels flip; measured 0.0122 with the instanced vertex stage, 0.0097 before it).
    EXPECT_LE(d.maxDiff, 1) << "at " << d.worstX << "," << d.worstY;
    EXPECT_LT(d.worstMean(), 0.02);
}

INSTANTIATE_TEST_SUITE_P(Models, RendererProperties,
                         ::testing::Values(ShadingModel::Phong, ShadingModel::Gouraud,
                                           ShadingModel::Blinn),
                         [](const auto& p) {
                             return std::string(
                                 kShadingShorthands[static_cast<std::size_t>(p.param)].name);
                         });

class Renderer : public test::GlTest {};

TEST_F(Renderer, CullingTheChaptersCubeAsItIsWouldLoseThreeFaces) {
    // Why the rewinding matters: with the data as printed, culling removes visible faces.
    const Scene scene = smallScene(ShadingModel::Phong);
    SceneRenderer good;
    SceneRenderer broken(ShaderLibrary::fromEnvironment(), seedWinding(/*cull=*/true));
    EXPECT_GT(compareImages(renderImage(good, scene), renderImage(broken, scene)).maxDiff, 50);
}

TEST_F(Renderer, FlatNormalsNeedTheRewoundCube) {
    // Flat shading takes its normal from the winding: on the chapter's data as printed, three
    // faces get inward normals and go dark. The rewound cube is what makes flat right.
    Scene scene = smallScene(ShadingModel::Flat);
    SceneRenderer rewound;
    SceneRenderer chapter(ShaderLibrary::fromEnvironment(), seedWinding(/*cull=*/false));
    EXPECT_GT(compareImages(renderImage(rewound, scene), renderImage(chapter, scene)).maxDiff, 50);
    scene.shading.space = LightingSpace::View;
    const Image view = renderImage(rewound, scene);
    scene.shading.space = LightingSpace::World;
    EXPECT_LE(compareImages(renderImage(rewound, scene), view).maxDiff, 1);
}

TEST_F(Renderer, FlatEqualsPhongOnTheCube) {
    // The cube's stored normals are its face normals, so cross-product normals change nothing.
    const Scene scene = smallScene(ShadingModel::Phong);
    Scene flat = scene;
    test::useShading(flat, "flat");
    SceneRenderer renderer;
    EXPECT_LE(compareImages(renderImage(renderer, scene), renderImage(renderer, flat)).maxDiff, 1);
}

TEST_F(Renderer, GuardChangesTheImageOnlyWhereTheLightIsBehindAFace) {
    Scene scene;
    scene.width = 320;
    scene.height = 240;
    scene.lights[0].position = {2.0f, 0.3f, 0.3f};
    scene.camera.position = {-2.4f, 2.2f, 1.0f};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.materials[0].shininess = 4.0f;
    SceneRenderer renderer;
    const Image guarded = renderImage(renderer, scene);
    scene.shading.specularGuard = false;
    const Image leaking = renderImage(renderer, scene);
    EXPECT_GT(compareImages(guarded, leaking).maxDiff, 20);
    // The default scene's light is in front of all three visible faces: no difference there.
    Scene seed;
    seed.width = 320;
    seed.height = 240;
    const Image a = renderImage(renderer, seed);
    seed.shading.specularGuard = false;
    EXPECT_EQ(compareImages(a, renderImage(renderer, seed)).maxDiff, 0);
}

TEST_F(Renderer, TheLightCubeReadsOnlyPositionsFromTheObjectsBuffer) {
    SceneRenderer renderer;
    auto attrib = [](GLuint vao, GLuint index, GLenum what) {
        glBindVertexArray(vao);
        GLint v = 0;
        glGetVertexAttribiv(index, what, &v);
        glBindVertexArray(0);
        return v;
    };
    const GLint vbo = static_cast<GLint>(renderer.vertexBuffer());
    EXPECT_EQ(attrib(renderer.objectVertexArray(), 0, GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING), vbo);
    EXPECT_EQ(attrib(renderer.lightVertexArray(), 0, GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING), vbo);
    EXPECT_EQ(attrib(renderer.lightVertexArray(), 0, GL_VERTEX_ATTRIB_ARRAY_STRIDE), 24);
    EXPECT_EQ(attrib(renderer.objectVertexArray(), 1, GL_VERTEX_ATTRIB_ARRAY_ENABLED), 1);
    EXPECT_EQ(attrib(renderer.lightVertexArray(), 1, GL_VERTEX_ATTRIB_ARRAY_ENABLED), 0);
    GLint size = 0;
    glBindBuffer(GL_ARRAY_BUFFER, renderer.vertexBuffer());
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
    // The chapter's 36 vertices, 6 floats each: the lit cube's buffer is the light cube's.
    EXPECT_EQ(size, static_cast<GLint>(36 * 6 * 4));
}

TEST_F(Renderer, TheContextIsCoreProfileThreeThreeOrNewerWithoutAWindow) {
    EXPECT_GE(epoxy_gl_version(), 33);
    GLint mask = 0;
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
    EXPECT_TRUE(mask & GL_CONTEXT_CORE_PROFILE_BIT);
    EXPECT_FALSE(gl::rendererString().empty());
    const std::string platform = context_->platformName();
    EXPECT_EQ(platform.rfind("EGL", 0), 0u) << platform;
}

}  // namespace
}  // namespace phonglab
