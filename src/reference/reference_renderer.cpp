// Ray casting reference: an independent path from scene to pixels, sharing only the equations.
// A RayScene answers the ray queries (Embree, or a scan where it is not built); the shading is
// the C++ lighting terms.
#include "reference/reference_renderer.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

#include "geometry/mesh_spec.h"
#include "geometry/triangle_soup.h"
#include "image/map_source.h"
#include "lighting/term_view.h"
#include "reference/ray_scene.h"
#include "util/out_of_memory.h"

namespace phonglab {

namespace {

std::uint8_t toUnorm8(float v) {
    // GL's float to normalized-integer conversion: clamp to [0, 1], then round to nearest.
    const float c = std::clamp(v, 0.0f, 1.0f);
    return static_cast<std::uint8_t>(std::lround(c * 255.0f));
}

Rgba8 toPixel(const glm::vec3& c) {
    return {toUnorm8(c.x), toUnorm8(c.y), toUnorm8(c.z), 255};
}

// What every light does at a point, summed (light_sums.glsl's lightsViewSums).
ViewSums lightsViewSums(const LightingFrame& f, const Material& m, const glm::vec3& fragPos,
                        const glm::vec3& normal) {
    ViewSums sums;
    for (std::size_t i = 0; i < f.lights.size(); ++i) {
        const LightSource& l = f.lights[i];
        addToViewSums(sums, lightTerms(l, m, fragPos, normal, f.viewPos, f.rules), l.color,
                      l.termColours, i == 0, f.rules);
    }
    return sums;
}

// Vertex evaluation: what a vertex passes on (light_sums.glsl's vertexLighting): the lights' sum
// for the lit and clip views, the view's own colour for the others.
glm::vec3 vertexLighting(TermView view, const LightingFrame& f, const Material& m,
                         const glm::vec3& fragPos, const glm::vec3& normal) {
    const ViewSums sums = lightsViewSums(f, m, fragPos, normal);
    if (view == TermView::Lit || view == TermView::Clip) {
        // The material's term colours multiply per term, so at the vertex.
        return f.materialTermColours ? litColor(sums, m, true) : sums.lit;
    }
    return viewColor(view, sums, m, f.materialTermColours, f.normalToWorld);
}

// Per fragment, from what the vertices passed on (light_sums.glsl's colorFromVertexLighting).
glm::vec3 colorFromVertexLighting(TermView view, const LightingFrame& f, const Material& m,
                                  const glm::vec3& lighting) {
    const glm::vec3 lit = f.materialTermColours ? lighting : lighting * m.color;
    if (view == TermView::Lit) return lit;
    if (view == TermView::Clip) return clipView(lit);
    return lighting;
}

}  // namespace

struct ReferenceRenderer::Prepared {
    // One instance of the scene: an object or a light cube.
    struct Instance {
        const Mesh* mesh = nullptr;
        const ObjectFrame* object = nullptr;  // null for a light cube
        std::uint32_t light = 0;              // a light cube's light
        glm::vec3 unlitColor{0.0f};           // a light cube's colour
    };
    std::unique_ptr<RayScene> rays = makeRayScene();
    std::vector<Instance> instances;  // by the ray scene's instance number
    // By material: its maps' chains, by MapSlot (null where it has none), loaded once.
    std::vector<std::array<std::shared_ptr<const MipChain>, 3>> maps;
    glm::dmat4 clipToWorld{1.0};

    void addInstance(const std::shared_ptr<const Mesh>& mesh, const glm::mat4& model,
                     Instance instance) {
        instance.mesh = mesh.get();  // kept alive by the ray scene
        rays->add(mesh, model);
        instances.push_back(instance);
    }
};

ReferenceRenderer::ReferenceRenderer(const Scene& scene, const MeshSource& meshes)
    : scene_(scene), frame_(lightingFrame(scene)), prepared_(std::make_unique<Prepared>()) {
    const LightingFrame& f = frame_;
    Prepared& p = *prepared_;
    // Each mesh once: a grid's copies are instances of one mesh.
    std::vector<std::shared_ptr<const Mesh>> slots;
    for (const MeshSpec& spec : f.meshes) slots.push_back(meshes(spec));
    p.maps.resize(scene.materials.size());
    for (const ObjectFrame& o : f.objects) {
        Prepared::Instance in;
        in.object = &o;
        const std::shared_ptr<const Mesh>& mesh = slots.at(o.mesh);
        if (o.maps != 0) {
            // As the GL side does (SceneRenderer::mappedPipeline): the maps need texture
            // coordinates, and each file is read now, before any pixel.
            if (mesh->uvs.size() != mesh->vertices.size() || mesh->uvs.empty()) {
                throw MeshError(meshText(f.meshes[o.mesh]) +
                                ": has no texture coordinates, and material " +
                                std::to_string(o.materialIndex) +
                                "'s lighting maps need them (an OBJ file's vt, on every face)");
            }
            auto& chains = p.maps[o.materialIndex];
            const MaterialSpec& spec = scene.materials[o.materialIndex];
            for (std::size_t i = 0; i < chains.size(); ++i) {
                if (!chains[i] && !spec.maps[i].empty()) chains[i] = loadMap(spec.maps[i]);
            }
        }
        p.addInstance(mesh, o.model, in);
    }
    if (!f.lightCubes.empty()) {
        const std::shared_ptr<const Mesh> cube = builtInMesh(MeshSpec{});
        for (const LightCubeFrame& c : f.lightCubes) {
            Prepared::Instance in;
            in.light = static_cast<std::uint32_t>(c.light);
            in.unlitColor = c.color;
            p.addInstance(cube, c.model, in);
        }
    }
    p.rays->commit();
    p.clipToWorld = glm::inverse(glm::dmat4(f.projection) * glm::dmat4(f.view));
}

ReferenceRenderer::~ReferenceRenderer() = default;

ReferenceRenderer::Ray ReferenceRenderer::rayThrough(int x, int y) const {
    const Prepared& p = *prepared_;
    auto unproject = [&](double ndcX, double ndcY, double ndcZ) {
        const glm::dvec4 q = p.clipToWorld * glm::dvec4(ndcX, ndcY, ndcZ, 1.0);
        return glm::dvec3(q) / q.w;
    };
    // Pixel centres, as GL samples them; row 0 is the top of the image.
    const double ndcX = 2.0 * (x + 0.5) / scene_.width - 1.0;
    const double ndcY = 1.0 - 2.0 * (y + 0.5) / scene_.height;
    // From the near plane to the far plane: exactly the depths GL's clipping keeps.
    const glm::dvec3 nearPoint = unproject(ndcX, ndcY, -1.0);
    return {nearPoint, unproject(ndcX, ndcY, 1.0) - nearPoint};
}

std::optional<RayHit> ReferenceRenderer::intersect(int x, int y) const {
    const Ray r = rayThrough(x, y);
    return prepared_->rays->nearest(glm::vec3(r.origin), glm::vec3(r.direction));
}

bool ReferenceRenderer::nearTriangleEdge(int x, int y, const Mesh& mesh, std::uint32_t prim,
                                         const glm::mat4& model) const {
    // The corners in window pixels (x right, y down as the image's rows), and the distance of
    // the pixel's centre from each edge's line.
    const glm::dmat4 toClip =
        glm::dmat4(frame_.projection) * glm::dmat4(frame_.view) * glm::dmat4(model);
    glm::dvec2 c[3];
    for (std::uint32_t k = 0; k < 3; ++k) {
        const glm::dvec4 q =
            toClip * glm::dvec4(mesh.vertices[mesh.indices[prim * 3 + k]].position, 1.0);
        if (q.w <= 0.0) return false;  // behind the eye: the edge is clipped, not snapped
        c[k] = {(q.x / q.w + 1.0) * 0.5 * scene_.width, (1.0 - q.y / q.w) * 0.5 * scene_.height};
    }
    const glm::dvec2 centre(x + 0.5, y + 0.5);
    for (int k = 0; k < 3; ++k) {
        const glm::dvec2 a = c[k], b = c[(k + 1) % 3];
        const double len = glm::length(b - a);
        if (len == 0.0) return true;
        const glm::dvec2 d = b - a, e = centre - a;
        if (std::abs(d.x * e.y - d.y * e.x) / len < kTriangleEdge) return true;
    }
    return false;
}

ReferenceRenderer::QuadUvs ReferenceRenderer::uvsOnPlane(int qx, int firstRow, int aboveRow,
                                                         const Mesh& mesh, std::uint32_t prim,
                                                         const glm::mat4& model) const {
    glm::dvec3 corner[3];
    glm::dvec2 uv[3];
    for (std::uint32_t k = 0; k < 3; ++k) {
        const std::uint32_t i = mesh.indices[prim * 3 + k];
        corner[k] = glm::dvec3(glm::dmat4(model) * glm::dvec4(mesh.vertices[i].position, 1.0));
        uv[k] = glm::dvec2(mesh.uvs[i]);
    }
    const glm::dvec3 e1 = corner[1] - corner[0], e2 = corner[2] - corner[0];
    const glm::dvec3 n = glm::cross(e1, e2);
    const double area = glm::dot(n, n);
    // The point where the ray meets the triangle's plane, and its barycentric weights there
    // (outside the triangle some are negative: GL's plane equations extend the same way).
    auto at = [&](int x, int y) {
        const Ray r = rayThrough(x, y);
        const double along = glm::dot(n, r.direction);
        if (along == 0.0) return glm::vec2(uv[0]);  // the ray runs in the plane: no better answer
        const glm::dvec3 q = r.origin + r.direction * (glm::dot(n, corner[0] - r.origin) / along);
        const double w1 = glm::dot(glm::cross(q - corner[0], e2), n) / area;
        const double w2 = glm::dot(glm::cross(e1, q - corner[0]), n) / area;
        return glm::vec2((1.0 - w1 - w2) * uv[0] + w1 * uv[1] + w2 * uv[2]);
    };
    return {at(qx, firstRow), at(qx + 1, firstRow), at(qx, aboveRow)};
}

std::optional<ReferenceHit> ReferenceRenderer::trace(int x, int y) const {
    const Prepared& p = *prepared_;
    const std::optional<RayHit> rh = intersect(x, y);
    if (!rh) return std::nullopt;

    const Prepared::Instance& in = p.instances[rh->instance];
    const Mesh& mesh = *in.mesh;  // kept alive by the ray scene
    const std::uint32_t prim = rh->primitive;
    const bool faceNormals = scene_.shading.normals == NormalSource::Face;
    ReferenceHit out;
    if (in.object == nullptr) {
        out.surface = SurfaceId::lightCube(in.light, mesh.groups[prim]);
        out.color = in.unlitColor;
        return out;
    }
    const ObjectFrame& o = *in.object;
    // Flat normals make every triangle a surface of its own; otherwise its smooth group is.
    // The frame's object (a copy of the grid is one of its own), not the scene's.
    out.surface = SurfaceId::object(static_cast<std::uint32_t>(&o - frame_.objects.data()),
                                    faceNormals ? prim : mesh.groups[prim]);
    glm::vec3 lighting[3], normal[3];
    for (int k = 0; k < 3; ++k) {
        const Vertex& v = mesh.vertices[mesh.indices[prim * 3 + static_cast<std::uint32_t>(k)]];
        lighting[k] = glm::vec3(o.toLighting * glm::vec4(v.position, 1.0f));
        normal[k] = o.normalMatrix * v.normal;
    }
    const glm::vec3 faceNormal =
        (o.mirrored ? -1.0f : 1.0f) *
        glm::normalize(glm::cross(lighting[1] - lighting[0], lighting[2] - lighting[0]));
    const float w1 = rh->u;
    const float w2 = rh->v;
    const float w0 = 1.0f - w1 - w2;
    auto lerp3 = [&](const glm::vec3(&a)[3]) { return w0 * a[0] + w1 * a[1] + w2 * a[2]; };
    out.barycentric = {w0, w1, w2};
    const TermView view = scene_.shading.view;
    const bool perVertex = scene_.shading.evaluate == Evaluate::Vertex;
    Material m = o.material;
    // The maps, sampled as GL samples them at this pixel: the uv interpolated, its change
    // across the pixel's 2x2 quad (in GL's window rows, from the bottom) from the rays of the
    // quad's pixels on the triangle's plane. Gouraud has none (validateScene refuses the two).
    // The uv view shows the coordinates without maps too (black on a mesh with none, as GL's
    // attribute reads (0, 0) there).
    const bool hasUvs = !mesh.uvs.empty() && mesh.uvs.size() == mesh.vertices.size();
    if ((o.maps != 0 || view == TermView::Uv) && !perVertex && hasUvs) {
        const std::uint32_t i0 = mesh.indices[prim * 3], i1 = mesh.indices[prim * 3 + 1],
                            i2 = mesh.indices[prim * 3 + 2];
        out.uv = w0 * mesh.uvs[i0] + w1 * mesh.uvs[i1] + w2 * mesh.uvs[i2];
        // The uv view's fract() jumps from 1 to 0 at whole numbers (a sphere's seam): there GL's
        // float uv may be on either side.
        if (view == TermView::Uv) {
            const glm::vec2 off = glm::abs(out.uv - glm::round(out.uv));
            out.sampleEdge = off.x < kWholeUvEdge || off.y < kWholeUvEdge;
        }
    }
    if (o.maps != 0 && !perVertex) {
        out.maps = o.maps;
        const int windowY = scene_.height - 1 - y;
        const int qx = x & ~1, qy = windowY & ~1;
        auto row = [&](int wy) { return scene_.height - 1 - wy; };
        const QuadUvs q = uvsOnPlane(qx, row(qy), row(qy + 1), mesh, prim, o.model);
        out.uvDerivatives.dx = q.right - q.first;
        out.uvDerivatives.dy = q.above - q.first;
        const auto& chains = p.maps[o.materialIndex];
        glm::vec3* texel[3] = {&out.texels.diffuse, &out.texels.specular, &out.texels.emission};
        bool firstMap = true;
        for (std::size_t k = 0; k < chains.size(); ++k) {
            if (!chains[k]) continue;
            if (std::exchange(firstMap, false)) {
                out.levelOfDetail = levelOfDetail(*chains[k], out.uvDerivatives);
            }
            *texel[k] =
                glm::vec3(sampleTexture(*chains[k], scene_.mapFilter, out.uv, out.uvDerivatives));
            out.texelContrast =
                std::max(out.texelContrast,
                         sampleContrast(*chains[k], scene_.mapFilter, out.uv, out.uvDerivatives));
            if (scene_.mapFilter == TextureFilter::Nearest) {
                const Image& base = chains[k]->level(0);
                const glm::vec2 st = out.uv * glm::vec2(static_cast<float>(base.width()),
                                                        static_cast<float>(base.height()));
                const glm::vec2 off = glm::abs(st - glm::round(st));
                out.sampleEdge = out.sampleEdge || off.x < kTexelEdge || off.y < kTexelEdge;
            }
        }
        out.sampleEdge = out.sampleEdge || nearTriangleEdge(x, y, mesh, prim, o.model);
        m = withMapTexels(m, o.maps, out.texels, o.tint);
    }
    for (int k = 0; k < 3; ++k) {
        out.corners[k] = lighting[k];
        out.cornerNormals[k] = faceNormals ? faceNormal : normal[k];
        // What each vertex passes on: only vertex evaluation lights the corners.
        if (perVertex) {
            out.cornerLight[k] =
                vertexLighting(view, frame_, m, lighting[k], faceNormals ? faceNormal : normal[k]);
        }
    }
    out.fragPos = lerp3(lighting);
    out.normal = faceNormals ? faceNormal : lerp3(normal);
    // On a hard cone's edge, lit or not is a float's last bits: GL may take either side.
    for (const LightSource& l : frame_.lights) {
        // A hard edge, or one a hair from it (a check's inside-out cone).
        if (l.kind != LightKind::Spot || std::abs(l.cosInner - l.cosOuter) > kNearlyHardCone)
            continue;
        const float theta =
            glm::dot(glm::normalize(l.position - out.fragPos), glm::normalize(-l.direction));
        out.sampleEdge = out.sampleEdge || std::abs(theta - l.cosOuter) < kHardConeEdge;
    }
    if (perVertex) {
        out.vertexLight = lerp3(out.cornerLight);
        out.color = colorFromVertexLighting(view, frame_, m, out.vertexLight);
    } else {
        ViewSums sums = lightsViewSums(frame_, m, out.fragPos, out.normal);
        sums.emission = out.texels.emission * o.tint;
        sums.uv = out.uv;
        out.color = viewColor(view, sums, m, frame_.materialTermColours, frame_.normalToWorld);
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

template <typename Row>
void ReferenceRenderer::forEachRow(Row row) const {
    // Rows are handed out one at a time to a thread a core: traces share nothing but reads.
    std::atomic<int> nextRow{0};
    auto work = [&] {
        for (int y = nextRow++; y < scene_.height; y = nextRow++) row(y);
    };
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const unsigned threads = std::min<unsigned>(cores, static_cast<unsigned>(scene_.height));
    std::vector<std::thread> pool;
    for (unsigned i = 1; i < threads; ++i) {
        try {
            pool.emplace_back(work);
        } catch (const std::system_error&) {
            break;  // no more threads to be had (a process limit): the rows still get done
        }
    }
    work();
    for (std::thread& t : pool) t.join();
}

ReferenceImage ReferenceRenderer::render() const {
    const Gamma gamma = scene_.shading.gamma;
    ReferenceImage out{
        Image(scene_.width, scene_.height, toPixel(encodeOutput(gamma, scene_.background))),
        std::vector<SurfaceId>(static_cast<std::size_t>(scene_.width) *
                               static_cast<std::size_t>(scene_.height)),
        {}};
    out.ties.assign(out.surfaces.size(), 0);
    forEachRow([&](int y) {
        for (int x = 0; x < scene_.width; ++x) {
            const auto hit = trace(x, y);
            if (!hit) continue;
            const glm::vec3 shown = encodeOutput(gamma, hit->color);
            out.color.at(x, y) = toPixel(shown);
            for (int c = 0; c < 3; ++c) {
                const float v = std::clamp(shown[c], 0.0f, 1.0f) * 255.0f;
                if (std::abs(v - std::floor(v) - 0.5f) < 0.02f) {
                    out.ties[static_cast<std::size_t>(y) * scene_.width + x] |=
                        static_cast<std::uint8_t>(1u << c);
                }
            }
            std::uint8_t& tie = out.ties[static_cast<std::size_t>(y) * scene_.width + x];
            if (hit->sampleEdge) tie |= kSampleEdgeBit;
            if (hit->texelContrast > kWeightBoundContrast) tie |= kWeightBoundBit;
            out.surfaces[static_cast<std::size_t>(y) * scene_.width + x] = hit->surface;
        }
    });
    return out;
}

std::size_t ReferenceRenderer::castPrimaryRays() const {
    std::atomic<std::size_t> hits{0};
    forEachRow([&](int y) {
        std::size_t rowHits = 0;
        for (int x = 0; x < scene_.width; ++x) rowHits += intersect(x, y) ? 1 : 0;
        hits += rowHits;
    });
    return hits;
}

ReferenceImage renderReference(const Scene& scene, const MeshSource& meshes) {
    return ReferenceRenderer(scene, meshes).render();
}

}  // namespace phonglab
