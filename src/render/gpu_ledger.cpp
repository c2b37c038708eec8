// Reading the LEDGER variant's eight float outputs back, one pass for what the lights share and
// one a light.
#include "render/gpu_ledger.h"

#include <glm/vec4.hpp>

#include "gl/gl_error.h"
#include "render/offscreen_target.h"

namespace phonglab {

namespace {
glm::vec3 xyz(const glm::vec4& v) {
    return {v.x, v.y, v.z};
}
}  // namespace

PixelLedger gpuLedger(SceneRenderer& renderer, const Scene& scene, int x, int y,
                      const PixelLedger& reference) {
    PixelLedger out;
    out.hit = reference.hit;
    out.index = reference.index;
    out.object = reference.object;
    out.copy = reference.copy;
    out.material = reference.material;
    if (reference.hit != SurfaceKind::Object) return out;

    Scene lit = scene;
    lit.shading.view = TermView::Lit;
    lit.shading.gamma = Gamma::Linear;  // the figures before the output's encoding
    Scene perFragment = lit;
    perFragment.shading.evaluate = Evaluate::Fragment;

    // A 2x2 target holding the pixel's quad of the scene's viewport: the viewport is shifted by
    // an even number of pixels, so the rasterizer samples the same points and the quads are the
    // render's (a map's level of detail comes from the quad), and eight full-size float targets
    // (60 MB at 800x600) need not be allocated and cleared. The pixel is (x & 1, wy & 1) in it.
    constexpr int kOutputs = 8;
    const int wy = scene.height - 1 - y;  // GL's window row, from the bottom
    OffscreenTarget target(2, 2, TargetFormat::Rgba32F, kOutputs);
    const ViewportOrigin shifted{-(x & ~1), -(wy & ~1)};
    const int tx = x & 1, ty = 1 - (wy & 1);  // pixelFloats' rows run from the top
    target.bind();
    auto pass = [&](int page) {
        DrawDescription d;
        d.origin = shifted;
        d.region = PixelRect{x, y, 1, 1};
        d.ledgerPage = page;
        renderer.draw(perFragment, d);
        gl::checkGlError("drawing the pixel ledger's figures");
        std::vector<glm::vec4> v;
        for (int k = 0; k < kOutputs; ++k) v.push_back(target.pixelFloats(k, tx, ty));
        return v;
    };
    const auto shared = pass(0);
    out.position = xyz(shared[0]);
    out.normalInterpolated = xyz(shared[1]);
    out.normal = xyz(shared[2]);
    const glm::vec3 toViewer = xyz(shared[3]);
    out.fragmentColor = xyz(shared[4]);
    if (reference.maps) {
        MapLedger maps;
        maps.uv = {shared[5].x, shared[5].y};
        maps.texels.emission = {shared[5].z, shared[5].w, shared[6].w};
        maps.texels.diffuse = xyz(shared[6]);
        maps.texels.specular = xyz(shared[7]);
        maps.levelOfDetail = reference.maps->levelOfDetail;  // GL 3.3 has no query for it
        out.maps = maps;
    }
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const auto v = pass(static_cast<int>(i) + 1);
        LightLedger l;
        for (const LightLedgerField& field : kLightLedgerFields) {
            if (field.output < 0) continue;
            const glm::vec4& at = v[static_cast<std::size_t>(field.output)];
            if (field.vector != nullptr) {
                l.*field.vector = xyz(at);
            } else {
                l.*field.scalar = at[field.component];
            }
        }
        l.toViewer = toViewer;  // the shared pass's
        out.lights.push_back(l);
    }
    out.colorUnclamped = out.fragmentColor;

    if (scene.shading.evaluate == Evaluate::Vertex && reference.gouraud) {
        // The Gouraud pixel itself, unclamped.
        OffscreenTarget colour(2, 2, TargetFormat::Rgba32F);
        colour.bind();
        DrawDescription d;
        d.origin = shifted;
        d.region = PixelRect{x, y, 1, 1};
        renderer.draw(lit, d);
        GouraudLedger g = *reference.gouraud;
        g.interpolated = xyz(colour.pixelFloats(0, tx, ty));
        out.gouraud = g;
        out.colorUnclamped = g.interpolated;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return out;
}

}  // namespace phonglab
