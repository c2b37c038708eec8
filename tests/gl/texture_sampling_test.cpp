// GL's texture sampling against the CPU sampler the reference uses (image/texture_sampler): a
// map on a plane in perspective, near (magnified), tilted and far (minified over several mip
// levels), with each filter, drawn by a real driver and computed on the CPU from the texture
// coordinates at the pixels of each 2x2 quad.
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "gl/gl_fixture.h"
#include "gl/gl_object.h"
#include "gl/shader_program.h"
#include "image/image_compare.h"
#include "render/learner_program.h"
#include "render/map_texture.h"
#include "render/offscreen_target.h"
#include "render/render_image.h"
#include "scene/scene_flags.h"
#include "support/reference_check.h"
#include "support/test_folder.h"

namespace phonglab {
namespace {

constexpr int kWidth = 128, kHeight = 96;
constexpr float kRepeat = 3.0f;  // the map three times across the plane: GL_REPEAT's seams

// A map with something at every scale: a fine sine in red, 8-texel checks in green, a ramp in
// blue, so that a wrong level, a wrong weight or a wrong wrap shows.
Image testMap() {
    Image img(64, 64);
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 64; ++x) {
            const double r = 127.5 + 127.5 * std::sin(2.0 * 3.14159265358979 * x / 16.0);
            const bool check = ((x / 8) + (y / 8)) % 2 == 0;
            img.at(x, y) = {static_cast<std::uint8_t>(std::lround(r)),
                            static_cast<std::uint8_t>(check ? 230 : 20),
                            static_cast<std::uint8_t>(y * 4), 255};
        }
    }
    return img;
}

struct View {
    const char* name;
    glm::vec3 eye;
};
struct SamplingCase {
    std::string name;
    TextureFilter filter;
    View view;
};
void PrintTo(const SamplingCase& c, std::ostream* os) {
    *os << c.name;
}

// The plane z = 0, [-1, 1] both ways, its texture coordinates (x + 1) / 2 and (y + 1) / 2 times
// kRepeat.
glm::vec2 planeUv(const glm::vec3& p) {
    return glm::vec2((p.x + 1.0f) * 0.5f, (p.y + 1.0f) * 0.5f) * kRepeat;
}

class TextureSampling : public test::GlTestWithParam<SamplingCase> {};

TEST_P(TextureSampling, GlSamplesWhatTheCpuSamplerComputes) {
    const SamplingCase& c = GetParam();
    const MipChain chain(testMap());
    const glm::mat4 mvp =
        glm::perspective(glm::radians(45.0f), static_cast<float>(kWidth) / kHeight, 0.1f, 100.0f) *
        glm::lookAt(c.view.eye, glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, 1.0f));

    const gl::ShaderStage stages[] = {
        {GL_VERTEX_SHADER,
         "#version 330 core\n"
         "layout(location = 0) in vec3 aPos;\n"
         "layout(location = 1) in vec2 aUv;\n"
         "uniform mat4 mvp;\n"
         "out vec2 vUv;\n"
         "void main() { vUv = aUv; gl_Position = mvp * vec4(aPos, 1.0); }\n",
         {"test.vert"},
         {},
         {}},
        {GL_FRAGMENT_SHADER,
         "#version 330 core\n"
         "uniform sampler2D map;\n"
         "in vec2 vUv;\n"
         "out vec4 color;\n"
         "void main() { color = texture(map, vUv); }\n",
         {"test.frag"},
         {},
         {}}};
    const gl::ShaderProgram::AttributeBinding attributes[] = {{"aPos", 0}, {"aUv", 1}};
    const gl::ShaderProgram program = gl::ShaderProgram::buildOpen(stages, attributes);
    const std::vector<float> quad = {-1, -1, 0, 0,       0,       1,  -1, 0, kRepeat, 0,
                                     1,  1,  0, kRepeat, kRepeat, -1, 1,  0, 0,       kRepeat};
    const std::vector<unsigned> indices = {0, 1, 2, 0, 2, 3};
    gl::VertexArrayName vao = gl::makeVertexArray();
    gl::BufferName vbo = gl::makeBuffer(), ebo = gl::makeBuffer();
    glBindVertexArray(vao.id());
    glBindBuffer(GL_ARRAY_BUFFER, vbo.id());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(quad.size() * sizeof(float)), quad.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo.id());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(indices.size() * sizeof(unsigned)), indices.data(),
                 GL_STATIC_DRAW);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(float), nullptr);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(float),
                          reinterpret_cast<void*>(3 * sizeof(float)));
    glEnableVertexAttribArray(1);

    OffscreenTarget target(kWidth, kHeight);
    target.bind();
    glViewport(0, 0, kWidth, kHeight);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glActiveTexture(GL_TEXTURE0);
    const gl::TextureName texture = uploadMap(chain, c.filter);
    program.use();
    glUniformMatrix4fv(program.uniformLocation("mvp"), 1, GL_FALSE, &mvp[0][0]);
    glUniform1i(program.uniformLocation("map"), 0);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, nullptr);
    const Image gl = target.readback();

    // The CPU side: the texture coordinates where each pixel's ray meets the plane (what
    // perspective-correct interpolation gives), the derivatives from the pixel's quad.
    const glm::mat4 inverse = glm::inverse(mvp);
    auto pointAt = [&](int wx, int wy) {
        const float x = (static_cast<float>(wx) + 0.5f) / kWidth * 2.0f - 1.0f;
        const float y = (static_cast<float>(wy) + 0.5f) / kHeight * 2.0f - 1.0f;
        glm::vec4 a = inverse * glm::vec4(x, y, -1.0f, 1.0f),
                  b = inverse * glm::vec4(x, y, 1.0f, 1.0f);
        const glm::vec3 p = glm::vec3(a) / a.w, q = glm::vec3(b) / b.w;
        return p + (q - p) * (p.z / (p.z - q.z));
    };
    Image cpu(kWidth, kHeight);
    std::vector<bool> mask(static_cast<std::size_t>(kWidth) * kHeight, false);
    int inside = 0;
    for (int iy = 0; iy < kHeight; ++iy) {
        for (int ix = 0; ix < kWidth; ++ix) {
            const int wy = kHeight - 1 - iy;
            const int qx = ix & ~1, qy = wy & ~1;  // the quad's first pixel, window coordinates
            const glm::vec3 p0 = pointAt(qx, qy), p1 = pointAt(qx + 1, qy),
                            p2 = pointAt(qx, qy + 1), p3 = pointAt(qx + 1, qy + 1);
            const glm::vec3 here = pointAt(ix, wy);
            // Only pixels whose whole quad lies on the plane, away from its edges.
            bool on = true;
            for (const glm::vec3& p : {p0, p1, p2, p3}) {
                on = on && std::abs(p.x) < 0.97f && std::abs(p.y) < 0.97f;
            }
            UvDerivatives d;
            d.dx = planeUv(p1) - planeUv(p0);
            d.dy = planeUv(p2) - planeUv(p0);
            // Off the plane the expected image is the clear colour, as a person looks at it.
            const glm::vec4 s = std::abs(here.x) <= 1.0f && std::abs(here.y) <= 1.0f
                                    ? sampleTexture(chain, c.filter, planeUv(here), d)
                                    : glm::vec4(0.0f);
            cpu.at(ix, iy) = {static_cast<std::uint8_t>(std::lround(s.x * 255.0f)),
                              static_cast<std::uint8_t>(std::lround(s.y * 255.0f)),
                              static_cast<std::uint8_t>(std::lround(s.z * 255.0f)), 255};
            if (on) {
                mask[static_cast<std::size_t>(iy) * kWidth + ix] = true;
                ++inside;
            }
        }
    }
    ASSERT_GT(inside, 600) << "the plane is too small in the view";
    const ImageDifference diff = compareImages(gl, cpu, mask);
    // Nearest and bilinear filtering differ only by the driver's rounding; trilinear by that
    // and a weight rounded to 8 bits: the GL tests' own thresholds, max 3/255, mean 0.5/255.
    const bool ok = diff.maxDiff <= test::kObjectTolerance.maxDiff &&
                    diff.worstMean() <= test::kObjectTolerance.meanDiff;
    EXPECT_TRUE(ok) << c.name << ": max " << diff.maxDiff << " at " << diff.worstX << ","
                    << diff.worstY << ", mean " << diff.worstMean() << "; images in "
                    << test::writeArtifacts("sampling-" + c.name, gl, cpu, mask);
}

std::vector<SamplingCase> samplingCases() {
    const View views[] = {{"near", {0.0f, -0.6f, 0.9f}},
                          {"tilted", {0.0f, -2.6f, 1.0f}},
                          {"far", {0.3f, -1.5f, 7.0f}}};
    std::vector<SamplingCase> out;
    for (std::size_t f = 0; f < kTextureFilterNames.size(); ++f) {
        for (const View& v : views) {
            out.push_back({std::string(kTextureFilterNames[f]) + "_" + v.name,
                           static_cast<TextureFilter>(f), v});
        }
    }
    return out;
}

INSTANTIATE_TEST_SUITE_P(Cases, TextureSampling, ::testing::ValuesIn(samplingCases()),
                         [](const auto& p) { return p.param.name; });

class TexCoordAttribute : public test::GlTest {};

// The meshes' texture coordinates reach a program at the chapter's aTexCoords (location 2): the
// chapter's cube seen head on shows its front face's (u, v) as red and green, (0.5, 0.5) in the
// middle, u growing to the right and v upwards, as the Lighting maps chapter lays them out.
TEST_F(TexCoordAttribute, TheChaptersCubeGivesItsCoordinatesToALearnersProgram) {
    const auto dir = test::freshTestFolder("uv-attribute");
    std::ofstream(dir / "uv.vert")
        << "#version 330 core\n"
           "layout (location = 0) in vec3 aPos;\n"
           "layout (location = 2) in vec2 aTexCoords;\n"
           "uniform mat4 model; uniform mat4 view; uniform mat4 projection;\n"
           "out vec2 TexCoords;\n"
           "void main() { TexCoords = aTexCoords;\n"
           "  gl_Position = projection * view * model * vec4(aPos, 1.0); }\n";
    std::ofstream(dir / "uv.frag") << "#version 330 core\n"
                                      "in vec2 TexCoords; out vec4 FragColor;\n"
                                      "void main() { FragColor = vec4(TexCoords, 0.0, 1.0); }\n";
    const LearnerProgram program =
        LearnerProgram::build({(dir / "uv.vert").string(), (dir / "uv.frag").string()});
    const Scene scene = sceneFromArgs(
        {"--size", "65x49", "--camera", "0,0,3", "--target", "0,0,0", "--no-light-cube"});
    SceneRenderer renderer;
    const Image img = renderImage(renderer, scene, DrawDescription{}.withProgram(program));
    const Rgba8 middle = img.at(32, 24);
    EXPECT_NEAR(middle.r, 128, 1);
    EXPECT_NEAR(middle.g, 128, 1);
    EXPECT_EQ(middle.b, 0);
    EXPECT_GT(img.at(40, 24).r, middle.r + 20);  // u grows to the right
    EXPECT_GT(img.at(32, 16).g, middle.g + 20);  // v grows upwards (rows go down)
    EXPECT_NEAR(img.at(40, 24).g, middle.g, 1);
}

}  // namespace
}  // namespace phonglab
