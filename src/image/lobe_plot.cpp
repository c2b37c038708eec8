// Polar curves of the lobes around the point, radius 1 at full strength.
#include "image/lobe_plot.h"

#include <cmath>

#include "image/draw.h"
#include "lighting/vector_colours.h"

namespace phonglab {

namespace {
Rgba8 rgb8(const glm::vec3& c) {
    return {static_cast<std::uint8_t>(c.x * 255.0f + 0.5f),
            static_cast<std::uint8_t>(c.y * 255.0f + 0.5f),
            static_cast<std::uint8_t>(c.z * 255.0f + 0.5f), 255};
}
}  // namespace

Image lobePlot(const Lobe& lobe) {
    Image img(kLobePlotWidth, kLobePlotHeight, {20, 20, 24, 255});
    const float cx = kLobePlotWidth * 0.5f;
    const float cy = kLobePlotHeight - 12.0f;
    const float radius = kLobePlotHeight - 30.0f;
    auto x = [&](float a, float r) { return cx + std::sin(a) * r * radius; };
    auto y = [&](float a, float r) { return cy - std::cos(a) * r * radius; };
    drawLine(img, cx - radius, cy, cx + radius, cy, {90, 90, 90, 255});  // the surface
    drawLine(img, cx, cy, x(0.0f, 1.05f), y(0.0f, 1.05f), rgb8(vectorColour(ModelVector::N)));
    drawLine(img, cx, cy, x(lobe.lightAngle, 1.05f), y(lobe.lightAngle, 1.05f),
             rgb8(vectorColour(ModelVector::L)));
    for (std::size_t i = 1; i < lobe.anglesRadians.size(); ++i) {
        const float a0 = lobe.anglesRadians[i - 1], a1 = lobe.anglesRadians[i];
        drawLine(img, x(a0, lobe.diffuse[i - 1]), y(a0, lobe.diffuse[i - 1]),
                 x(a1, lobe.diffuse[i]), y(a1, lobe.diffuse[i]), rgb8(kDiffuseLobeColour));
        drawLine(img, x(a0, lobe.specular[i - 1]), y(a0, lobe.specular[i - 1]),
                 x(a1, lobe.specular[i]), y(a1, lobe.specular[i]), rgb8(kSpecularLobeColour));
    }
    drawDot(img, x(lobe.viewAngle, lobe.specularAtView), y(lobe.viewAngle, lobe.specularAtView),
            4.0f, rgb8(vectorColour(ModelVector::V)));
    return img;
}

}  // namespace phonglab
