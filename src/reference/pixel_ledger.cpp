// The CPU side of the pixel ledger: the reference's ray, terms and, for Gouraud, its triangle.
#include "reference/pixel_ledger.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "reference/reference_renderer.h"

namespace phonglab {

PixelLedger referenceLedger(const Scene& scene, int x, int y, const MeshSource& meshes) {
    Scene lit = scene;
    lit.shading.view = TermView::Lit;
    const ReferenceRenderer ref(lit, meshes);
    PixelLedger out;
    const auto hit = ref.trace(x, y);
    if (!hit) return out;
    out.hit = hit->surface.kind();
    out.index = hit->surface.index();
    if (out.hit != SurfaceKind::Object) {
        out.colorUnclamped = hit->color;
        return out;
    }
    const LightingFrame& f = ref.frame();
    const ObjectFrame& o = f.objects[out.index];
    // With maps, the material as this pixel lit it: the texels in place of its colours.
    const Material m = withMapTexels(o.material, hit->maps, hit->texels, o.tint);
    if (hit->maps != 0) {
        MapLedger maps;
        maps.uv = hit->uv;
        maps.texels = hit->texels;
        maps.levelOfDetail = hit->levelOfDetail;  // the reference's own, as it sampled
        out.maps = maps;
    }
    out.object = f.objects[out.index].index;
    out.copy = f.objects[out.index].copy;
    out.material = m;
    out.position = hit->fragPos;
    out.normalInterpolated = hit->normal;
    const std::vector<LightTerms> terms = ref.termsAt(*hit);
    for (const LightTerms& t : terms) {
        LightLedger l;
        l.toLight = t.L;
        l.toViewer = t.V;
        l.reflected = t.R;
        l.halfway = t.H;
        l.distance = t.distance;
        l.attenuation = t.attenuation;
        l.spot = t.spotIntensity;
        l.nDotL = t.NdotL;
        l.rDotV = t.RdotV;
        l.nDotH = t.NdotH;
        l.ambient = t.ambient * m.ambientColor;
        l.diffuse = t.diffuse * m.diffuseColor;
        l.specular = t.specular * m.specularColor;
        out.fragmentColor += l.ambient + l.diffuse + l.specular;
        out.lights.push_back(l);
    }
    out.fragmentColor += hit->texels.emission * o.tint;  // black without an emission map
    out.normal = terms.empty() ? glm::vec3(0.0f) : terms[0].N;
    out.colorUnclamped = out.fragmentColor;
    TriangleLedger triangle;
    for (int k = 0; k < 3; ++k) {
        triangle.corners[k] = hit->corners[k];
        triangle.cornerNormals[k] = hit->cornerNormals[k];
    }
    triangle.barycentric = hit->barycentric;
    out.triangle = triangle;
    if (scene.shading.evaluate == Evaluate::Vertex) {
        GouraudLedger g;
        for (int k = 0; k < 3; ++k) {
            g.corners[k] = hit->corners[k];
            g.cornerColors[k] =
                f.materialTermColours ? hit->cornerLight[k] : hit->cornerLight[k] * m.color;
        }
        g.barycentric = hit->barycentric;
        g.interpolated = hit->color;
        out.gouraud = g;
        out.colorUnclamped = hit->color;
    }
    return out;
}

namespace {
struct Worst {
    double value = 0.0;
    void add(float a, float b) {
        value = std::max(value, std::abs(static_cast<double>(a) - b) /
                                    std::max(1.0, std::abs(static_cast<double>(b))));
    }
    void add(const glm::vec3& a, const glm::vec3& b) {
        for (int i = 0; i < 3; ++i) add(a[i], b[i]);
    }
};
}  // namespace

double ledgerDifference(const PixelLedger& a, const PixelLedger& b) {
    Worst w;
    w.add(a.position, b.position);
    w.add(a.normalInterpolated, b.normalInterpolated);
    w.add(a.normal, b.normal);
    w.add(a.fragmentColor, b.fragmentColor);
    w.add(a.colorUnclamped, b.colorUnclamped);
    if (a.maps.has_value() != b.maps.has_value()) return 1.0;
    if (a.maps) {
        w.add(glm::vec3(a.maps->uv, 0.0f), glm::vec3(b.maps->uv, 0.0f));
        w.add(a.maps->texels.diffuse, b.maps->texels.diffuse);
        w.add(a.maps->texels.specular, b.maps->texels.specular);
        w.add(a.maps->texels.emission, b.maps->texels.emission);
    }
    for (std::size_t i = 0; i < std::min(a.lights.size(), b.lights.size()); ++i) {
        const LightLedger& p = a.lights[i];
        const LightLedger& q = b.lights[i];
        for (const LightLedgerField& f : kLightLedgerFields) {
            if (f.vector != nullptr) {
                w.add(p.*f.vector, q.*f.vector);
            } else {
                w.add(p.*f.scalar, q.*f.scalar);
            }
        }
    }
    if (a.lights.size() != b.lights.size()) return 1.0;
    return w.value;
}

}  // namespace phonglab
