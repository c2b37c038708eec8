// Ray casting reference: an independent path from scene to pixels, sharing only the equations.
#include "reference/reference_renderer.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

#include "geometry/cube.h"
#include "lighting/term_view.h"

namespace phonglab {

namespace {

// One triangle ready to be hit and shaded.
struct PreparedTriangle {
    glm::dvec3 world[3];       // for intersection
    glm::vec3 lighting[3];     // positions in lighting space, for FragPos
    glm::vec3 normal[3];       // normals in lighting space (normal matrix applied)
    glm::vec3 vertexLight[3];  // vertex evaluation: what each vertex passes on (vertexLighting)
    glm::vec3 faceNormal;      // face normals: cross product of the lighting-space edges
    SurfaceId id;
    bool mirrored = false;      // its front faces are clockwise (a mirroring model matrix)
    const ObjectFrame* object;  // null for a light cube
    glm::vec3 unlitColor;       // a light cube's colour
};

// A group of triangles with a bounding sphere, so that most rays skip most triangles.
struct TriangleGroup {
    std::vector<PreparedTriangle> triangles;
    glm::dvec3 centre{0.0};
    double radius = 0.0;
};

void bound(TriangleGroup& g) {
    std::size_t n = 0;
    for (const PreparedTriangle& t : g.triangles) {
        for (const glm::dvec3& p : t.world) g.centre += p;
        n += 3;
    }
    if (n > 0) g.centre /= static_cast<double>(n);
    for (const PreparedTriangle& t : g.triangles) {
        for (const glm::dvec3& p : t.world) {
            g.radius = std::max(g.radius, glm::length(p - g.centre));
        }
    }
}

// Whether the segment origin + s * dir, s in [0, maxT], can touch the group's sphere. The
// distance from the centre to the ray's closest point is computed directly: b^2 - ac loses
// precision for a small sphere seen from far away and could drop grazing hits.
bool mayHit(const TriangleGroup& g, const glm::dvec3& origin, const glm::dvec3& dir, double maxT) {
    const glm::dvec3 oc = origin - g.centre;
    const double a = glm::dot(dir, dir);
    const double s = -glm::dot(oc, dir) / a;  // parameter of the closest point
    const glm::dvec3 h = oc + dir * s;
    const double r2 = g.radius * g.radius * (1.0 + 1e-6);
    const double d2 = glm::dot(h, h);
    if (d2 > r2) return false;
    const double half = std::sqrt((r2 - d2) / a);  // half the chord, in units of s
    return s + half >= 0.0 && s - half <= maxT;
}

struct Hit {
    double t;
    double b1, b2;  // barycentrics of vertices 1 and 2; vertex 0 gets 1 - b1 - b2
    const PreparedTriangle* triangle;
};

std::uint8_t toUnorm8(float v) {
    // GL's float to normalized-integer conversion: clamp to [0, 1], then round to nearest.
    const float c = std::clamp(v, 0.0f, 1.0f);
    return static_cast<std::uint8_t>(std::lround(c * 255.0f));
}

Rgba8 toPixel(const glm::vec3& c) {
    return {toUnorm8(c.x), toUnorm8(c.y), toUnorm8(c.z), 255};
}

bool isSmooth(std::span<const Vertex> mesh) {
    for (std::size_t t = 0; t * 3 + 2 < mesh.size(); ++t) {
        const glm::vec3 n = mesh[t * 3].normal;
        if (mesh[t * 3 + 1].normal != n || mesh[t * 3 + 2].normal != n) return true;
    }
    return false;
}

// One smooth surface is one face (0); on a faceted mesh (the cube), triangles with the same
// stored normal form one face; with face normals on a smooth mesh every triangle is one.
// Faceted meshes are small (the cube), so the search is cheap.
std::uint32_t faceIdOf(std::span<const Vertex> mesh, std::size_t triangle, bool smooth,
                       bool faceNormals) {
    if (smooth) return faceNormals ? static_cast<std::uint32_t>(triangle) : 0;
    const glm::vec3 n = mesh[triangle * 3].normal;
    for (std::size_t t = 0; t <= triangle; ++t) {
        if (mesh[t * 3].normal == n) return static_cast<std::uint32_t>(t);
    }
    return static_cast<std::uint32_t>(triangle);
}

// What every light does at a point, summed (blocks.glsl's lightsViewSums).
ViewSums lightsViewSums(const LightingFrame& f, const Material& m, const glm::vec3& fragPos,
                        const glm::vec3& normal) {
    ViewSums sums;
    for (std::size_t i = 0; i < f.lights.size(); ++i) {
        const LightSource& l = f.lights[i];
        addToViewSums(sums, lightTerms(l, m, fragPos, normal, f.viewPos, f.rules), l.color, i == 0,
                      f.rules);
    }
    return sums;
}

// Vertex evaluation: what a vertex passes on (blocks.glsl's vertexLighting): the lights' sum for
// the lit and clip views, the view's own colour for the others.
glm::vec3 vertexLighting(TermView view, const LightingFrame& f, const Material& m,
                         const glm::vec3& fragPos, const glm::vec3& normal) {
    const ViewSums sums = lightsViewSums(f, m, fragPos, normal);
    if (view == TermView::Lit || view == TermView::Clip) return sums.lit;
    return viewColor(view, sums, m.color, f.normalToWorld);
}

// Per fragment, from what the vertices passed on (blocks.glsl's colorFromVertexLighting).
glm::vec3 colorFromVertexLighting(TermView view, const Material& m, const glm::vec3& lighting) {
    if (view == TermView::Lit) return lighting * m.color;
    if (view == TermView::Clip) return clipView(lighting * m.color);
    return lighting;
}

// Moller-Trumbore, front faces only (counter-clockwise as seen from the ray's origin), because
// the GL renderer culls back faces.
std::optional<Hit> intersect(const glm::dvec3& origin, const glm::dvec3& dir, double maxT,
                             const PreparedTriangle& tri) {
    const glm::dvec3 e1 = tri.world[1] - tri.world[0];
    const glm::dvec3 e2 = tri.world[2] - tri.world[0];
    const glm::dvec3 p = glm::cross(dir, e2);
    const double facing = glm::dot(e1, p);
    // facing = -dot(dir, cross(e1, e2)): positive when the counter-clockwise side faces the ray,
    // which is the front unless the object's matrix mirrors.
    const double det = tri.mirrored ? -facing : facing;
    if (det <= 1e-15) return std::nullopt;  // back-facing or edge-on: GL would not draw it
    const double inv = 1.0 / facing;
    const glm::dvec3 s = origin - tri.world[0];
    const double b1 = glm::dot(s, p) * inv;
    if (b1 < 0.0 || b1 > 1.0) return std::nullopt;
    const glm::dvec3 q = glm::cross(s, e1);
    const double b2 = glm::dot(dir, q) * inv;
    if (b2 < 0.0 || b1 + b2 > 1.0) return std::nullopt;
    const double t = glm::dot(e2, q) * inv;
    if (t < 0.0 || t > maxT) return std::nullopt;
    return Hit{t, b1, b2, &tri};
}

}  // namespace

struct ReferenceRenderer::Prepared {
    std::vector<TriangleGroup> groups;  // one per object and per light cube
    glm::dmat4 clipToWorld{1.0};
};

ReferenceRenderer::ReferenceRenderer(const Scene& scene, const MeshSource& meshes)
    : scene_(scene), frame_(lightingFrame(scene)), prepared_(std::make_unique<Prepared>()) {
    const LightingFrame& f = frame_;
    const bool faceNormals = scene.shading.normals == NormalSource::Face;
    prepared_->groups.reserve(f.objects.size() + f.lightCubes.size());
    for (const ObjectFrame& o : f.objects) {
        const std::span<const Vertex> mesh = meshes(o.mesh);
        const glm::dmat4 model(o.model);
        const bool smooth = isSmooth(mesh);
        TriangleGroup g;
        for (std::size_t t = 0; t * 3 + 2 < mesh.size(); ++t) {
            PreparedTriangle tri{};
            for (int k = 0; k < 3; ++k) {
                const Vertex& v = mesh[t * 3 + k];
                tri.world[k] = glm::dvec3(model * glm::dvec4(glm::dvec3(v.position), 1.0));
                tri.lighting[k] = glm::vec3(o.toLighting * glm::vec4(v.position, 1.0f));
                tri.normal[k] = o.normalMatrix * v.normal;
            }
            tri.faceNormal = (o.mirrored ? -1.0f : 1.0f) *
                             glm::normalize(glm::cross(tri.lighting[1] - tri.lighting[0],
                                                       tri.lighting[2] - tri.lighting[0]));
            tri.mirrored = o.mirrored;
            for (int k = 0; k < 3; ++k) {
                const glm::vec3 n = faceNormals ? tri.faceNormal : tri.normal[k];
                tri.vertexLight[k] =
                    vertexLighting(scene.shading.view, f, o.material, tri.lighting[k], n);
            }
            tri.id = SurfaceId::object(static_cast<std::uint32_t>(o.index),
                                       faceIdOf(mesh, t, smooth, faceNormals));
            tri.object = &o;
            g.triangles.push_back(tri);
        }
        bound(g);
        prepared_->groups.push_back(std::move(g));
    }
    const std::span<const Vertex> cube = cubeVertices();
    for (const LightCubeFrame& c : f.lightCubes) {
        const glm::dmat4 model(c.model);
        TriangleGroup g;
        for (std::size_t t = 0; t * 3 + 2 < cube.size(); ++t) {
            PreparedTriangle tri{};
            for (int k = 0; k < 3; ++k) {
                tri.world[k] =
                    glm::dvec3(model * glm::dvec4(glm::dvec3(cube[t * 3 + k].position), 1.0));
            }
            tri.id = SurfaceId::lightCube(static_cast<std::uint32_t>(c.light),
                                          faceIdOf(cube, t, false, false));
            tri.object = nullptr;
            tri.unlitColor = c.color;
            g.triangles.push_back(tri);
        }
        bound(g);
        prepared_->groups.push_back(std::move(g));
    }
    prepared_->clipToWorld = glm::inverse(glm::dmat4(f.projection) * glm::dmat4(f.view));
}

ReferenceRenderer::~ReferenceRenderer() = default;

std::optional<ReferenceHit> ReferenceRenderer::trace(int x, int y) const {
    auto unproject = [&](double ndcX, double ndcY, double ndcZ) {
        const glm::dvec4 p = prepared_->clipToWorld * glm::dvec4(ndcX, ndcY, ndcZ, 1.0);
        return glm::dvec3(p) / p.w;
    };
    // Pixel centres, as GL samples them; row 0 is the top of the image.
    const double ndcX = 2.0 * (x + 0.5) / scene_.width - 1.0;
    const double ndcY = 1.0 - 2.0 * (y + 0.5) / scene_.height;
    // From the near plane to the far plane: exactly the depths GL's clipping keeps.
    const glm::dvec3 nearPoint = unproject(ndcX, ndcY, -1.0);
    const glm::dvec3 farPoint = unproject(ndcX, ndcY, 1.0);
    const glm::dvec3 dir = farPoint - nearPoint;
    std::optional<Hit> best;
    for (const TriangleGroup& g : prepared_->groups) {
        if (!mayHit(g, nearPoint, dir, best ? best->t : 1.0)) continue;
        for (const PreparedTriangle& tri : g.triangles) {
            const auto hit = intersect(nearPoint, dir, best ? best->t : 1.0, tri);
            if (hit) best = hit;
        }
    }
    if (!best) return std::nullopt;

    const PreparedTriangle& tri = *best->triangle;
    ReferenceHit out;
    out.surface = tri.id;
    if (tri.object == nullptr) {
        out.color = tri.unlitColor;
        return out;
    }
    const float w1 = static_cast<float>(best->b1);
    const float w2 = static_cast<float>(best->b2);
    const float w0 = 1.0f - w1 - w2;
    auto lerp3 = [&](const glm::vec3(&a)[3]) { return w0 * a[0] + w1 * a[1] + w2 * a[2]; };
    out.barycentric = {w0, w1, w2};
    for (int k = 0; k < 3; ++k) {
        out.corners[k] = tri.lighting[k];
        out.cornerLight[k] = tri.vertexLight[k];
    }
    out.fragPos = lerp3(tri.lighting);
    out.normal = scene_.shading.normals == NormalSource::Face ? tri.faceNormal : lerp3(tri.normal);
    const Material& m = tri.object->material;
    const TermView view = scene_.shading.view;
    if (scene_.shading.evaluate == Evaluate::Vertex) {
        out.vertexLight = lerp3(tri.vertexLight);
        out.color = colorFromVertexLighting(view, m, out.vertexLight);
    } else {
        out.color = viewColor(view, lightsViewSums(frame_, m, out.fragPos, out.normal), m.color,
                              frame_.normalToWorld);
    }
    return out;
}

std::vector<LightTerms> ReferenceRenderer::termsAt(const ReferenceHit& hit) const {
    std::vector<LightTerms> out;
    if (hit.surface.kind() != SurfaceKind::Object) return out;
    const Material& m = frame_.objects[hit.surface.index()].material;
    for (const LightSource& l : frame_.lights) {
        out.push_back(lightTerms(l, m, hit.fragPos, hit.normal, frame_.viewPos, frame_.rules));
    }
    return out;
}

ReferenceImage ReferenceRenderer::render() const {
    ReferenceImage out{Image(scene_.width, scene_.height, toPixel(scene_.background)),
                       std::vector<SurfaceId>(static_cast<std::size_t>(scene_.width) *
                                              static_cast<std::size_t>(scene_.height))};
    for (int y = 0; y < scene_.height; ++y) {
        for (int x = 0; x < scene_.width; ++x) {
            const auto hit = trace(x, y);
            if (!hit) continue;
            out.color.at(x, y) = toPixel(hit->color);
            out.surfaces[static_cast<std::size_t>(y) * scene_.width + x] = hit->surface;
        }
    }
    return out;
}

ReferenceImage renderReference(const Scene& scene) {
    return ReferenceRenderer(scene).render();
}

}  // namespace phonglab
