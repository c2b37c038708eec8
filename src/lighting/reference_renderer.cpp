// Ray casting reference: an independent path from scene to pixels, sharing only the equations.
#include "lighting/reference_renderer.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

#include "geometry/cube.h"
#include "lighting/phong_terms.h"
#include "scene/lighting_frame.h"

namespace phonglab {

namespace {

// One triangle ready to be hit and shaded.
struct PreparedTriangle {
    glm::dvec3 world[3];       // for intersection
    glm::vec3 lighting[3];     // positions in lighting space, for FragPos
    glm::vec3 normal[3];       // normals in lighting space (normal matrix applied)
    glm::vec3 vertexColor[3];  // gouraud's per-vertex light contribution
    glm::vec3 faceNormal;      // flat: cross product of the lighting-space edges
    SurfaceId id;
};

// A group of triangles with a bounding sphere, so that most rays skip most triangles.
struct TriangleGroup {
    std::vector<PreparedTriangle> triangles;
    glm::dvec3 centre{0.0};
    double radius = 0.0;
};

TriangleGroup bounded(std::vector<PreparedTriangle> triangles) {
    TriangleGroup g;
    g.triangles = std::move(triangles);
    std::size_t n = 0;
    for (const PreparedTriangle& t : g.triangles) {
        for (const glm::dvec3& p : t.world) g.centre += p;
        n += 3;
    }
    if (n > 0) g.centre /= static_cast<double>(n);
    for (const PreparedTriangle& t : g.triangles) {
        for (const glm::dvec3& p : t.world)
            g.radius = std::max(g.radius, glm::length(p - g.centre));
    }

    return g;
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

// See SurfaceId::face. Faceted meshes are small (the cube), so the search is cheap.
std::uint16_t faceIdOf(std::span<const Vertex> mesh, std::size_t triangle, bool smooth, bool flat) {
    if (smooth) return flat ? static_cast<std::uint16_t>(triangle) : 0;
    const glm::vec3 n = mesh[triangle * 3].normal;
    for (std::size_t t = 0; t <= triangle; ++t) {
        if (mesh[t * 3].normal == n) return static_cast<std::uint16_t>(t);
    }
    return static_cast<std::uint16_t>(triangle);
}

ShadingVectors vectorsAt(const glm::vec3& fragPos, const glm::vec3& normal,
                         const LightingFrame& f) {
    return {glm::normalize(normal), glm::normalize(f.lightPos - fragPos),
            glm::normalize(f.viewPos - fragPos)};
}

std::vector<PreparedTriangle> prepareObject(const Scene& scene, const LightingFrame& f,
                                            std::span<const Vertex> mesh) {
    std::vector<PreparedTriangle> out;
    const glm::dmat4 model(f.model);
    const bool smooth = isSmooth(mesh);
    const bool flat = scene.shading == ShadingModel::Flat;
    for (std::size_t t = 0; t * 3 + 2 < mesh.size(); ++t) {
        PreparedTriangle tri;
        for (int k = 0; k < 3; ++k) {
            const Vertex& v = mesh[t * 3 + k];
            tri.world[k] = glm::dvec3(model * glm::dvec4(glm::dvec3(v.position), 1.0));
            tri.lighting[k] = glm::vec3(f.toLighting * glm::vec4(v.position, 1.0f));
            tri.normal[k] = f.normalMatrix * v.normal;
        }
        tri.faceNormal = glm::normalize(
            glm::cross(tri.lighting[1] - tri.lighting[0], tri.lighting[2] - tri.lighting[0]));
        for (int k = 0; k < 3; ++k) {
            tri.vertexColor[k] =
                lightContribution(scene.phong, vectorsAt(tri.lighting[k], tri.normal[k], f),
                                  scene.light.color, false);
        }
        tri.id = {SurfaceObject::LitObject, faceIdOf(mesh, t, smooth, flat)};
        out.push_back(tri);
    }
    return out;
}

std::vector<PreparedTriangle> prepareLightCube(const LightingFrame& f,
                                               std::span<const Vertex> cube) {
    std::vector<PreparedTriangle> out;
    const glm::dmat4 model(f.lightCubeModel);
    for (std::size_t t = 0; t * 3 + 2 < cube.size(); ++t) {
        PreparedTriangle tri{};
        for (int k = 0; k < 3; ++k) {
            tri.world[k] =
                glm::dvec3(model * glm::dvec4(glm::dvec3(cube[t * 3 + k].position), 1.0));
        }
        tri.id = {SurfaceObject::LightCube, faceIdOf(cube, t, false, false)};
        out.push_back(tri);
    }
    return out;
}

// Moller-Trumbore, front faces only (counter-clockwise as seen from the ray's origin), because
// the GL renderer culls back faces.
std::optional<Hit> intersect(const glm::dvec3& origin, const glm::dvec3& dir, double maxT,
                             const PreparedTriangle& tri) {
    const glm::dvec3 e1 = tri.world[1] - tri.world[0];
    const glm::dvec3 e2 = tri.world[2] - tri.world[0];
    const glm::dvec3 p = glm::cross(dir, e2);
    const double det = glm::dot(e1, p);
    // det = -dot(dir, cross(e1, e2)): positive when the triangle's front faces the ray.
    if (det <= 1e-15) return std::nullopt;  // back-facing or edge-on: GL would not draw it
    const double inv = 1.0 / det;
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

glm::vec3 shade(const Scene& scene, const LightingFrame& f, const Hit& hit) {
    const PreparedTriangle& tri = *hit.triangle;
    if (tri.id.object == SurfaceObject::LightCube) return scene.light.color;
    const float w1 = static_cast<float>(hit.b1);
    const float w2 = static_cast<float>(hit.b2);
    const float w0 = 1.0f - w1 - w2;
    auto lerp3 = [&](const glm::vec3(&a)[3]) { return w0 * a[0] + w1 * a[1] + w2 * a[2]; };
    if (scene.shading == ShadingModel::Gouraud) return lerp3(tri.vertexColor) * scene.objectColor;
    const glm::vec3 fragPos = lerp3(tri.lighting);
    const glm::vec3 normal =
        scene.shading == ShadingModel::Flat ? tri.faceNormal : lerp3(tri.normal);
    const bool blinn = scene.shading == ShadingModel::Blinn;
    return lightContribution(scene.phong, vectorsAt(fragPos, normal, f), scene.light.color, blinn) *
           scene.objectColor;
}

}  // namespace

ReferenceImage renderReference(const Scene& scene, std::span<const Vertex> object) {
    const LightingFrame f = lightingFrame(scene);
    std::vector<TriangleGroup> groups;
    groups.push_back(bounded(prepareObject(scene, f, object)));
    if (scene.showLightCube) groups.push_back(bounded(prepareLightCube(f, cubeVertices())));

    ReferenceImage out{
        Image(scene.width, scene.height, toPixel(scene.background)),
        std::vector<SurfaceId>(static_cast<std::size_t>(scene.width) * scene.height)};
    const glm::dmat4 clipToWorld = glm::inverse(glm::dmat4(f.projection) * glm::dmat4(f.view));
    auto unproject = [&](double ndcX, double ndcY, double ndcZ) {
        const glm::dvec4 p = clipToWorld * glm::dvec4(ndcX, ndcY, ndcZ, 1.0);
        return glm::dvec3(p) / p.w;
    };
    for (int y = 0; y < scene.height; ++y) {
        for (int x = 0; x < scene.width; ++x) {
            // Pixel centres, as GL samples them; row 0 is the top of the image.
            const double ndcX = 2.0 * (x + 0.5) / scene.width - 1.0;
            const double ndcY = 1.0 - 2.0 * (y + 0.5) / scene.height;
            // From the near plane to the far plane: exactly the depths GL's clipping keeps.
            const glm::dvec3 nearPoint = unproject(ndcX, ndcY, -1.0);
            const glm::dvec3 farPoint = unproject(ndcX, ndcY, 1.0);
            const glm::dvec3 dir = farPoint - nearPoint;
            std::optional<Hit> best;
            for (const TriangleGroup& g : groups) {
                if (!mayHit(g, nearPoint, dir, best ? best->t : 1.0)) continue;
                for (const PreparedTriangle& tri : g.triangles) {
                    const auto hit = intersect(nearPoint, dir, best ? best->t : 1.0, tri);
                    if (hit) best = hit;
                }
            }
            if (!best) continue;
            out.color.at(x, y) = toPixel(shade(scene, f, *best));
            out.surfaces[static_cast<std::size_t>(y) * scene.width + x] = best->triangle->id;
        }
    }
    return out;
}

ReferenceImage renderReference(const Scene& scene) {
    return renderReference(scene, meshVertices(scene.mesh));
}

}  // namespace phonglab
