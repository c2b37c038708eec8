// Building meshes from triangle soups: welding, degenerate triangles, fitting and normals.
#include "geometry/triangle_soup.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <numeric>
#include <unordered_map>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace phonglab {

namespace {

// A float's bits (std::bit_cast, which the web build's libc++ lacks).
std::uint32_t bitsOf(float f) {
    std::uint32_t u = 0;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

// Hashes the bits of a few floats (values equal bit for bit are the same key).
template <std::size_t N>
struct FloatKey {
    std::uint32_t bits[N];
    friend bool operator==(const FloatKey&, const FloatKey&) = default;
};
template <std::size_t N>
struct FloatKeyHash {
    std::size_t operator()(const FloatKey<N>& k) const {
        std::uint64_t h = 1469598103934665603ull;
        for (std::uint32_t b : k.bits) h = (h ^ b) * 1099511628211ull;
        return static_cast<std::size_t>(h ^ (h >> 29));
    }
};
FloatKey<3> keyOf(const glm::vec3& p) {
    // +0 and -0 are one position.
    auto bits = [](float f) { return bitsOf(f == 0.0f ? 0.0f : f); };
    return {{bits(p.x), bits(p.y), bits(p.z)}};
}

glm::vec3 cornerPosition(const TriangleSoup& s, std::size_t t, int k) {
    return s.positions[s.triangles[t * 3 + static_cast<std::size_t>(k)]];
}

// Twice the triangle's area times its unit normal.
glm::vec3 areaNormal(const TriangleSoup& s, std::size_t t) {
    const glm::vec3 a = cornerPosition(s, t, 0);
    return glm::cross(cornerPosition(s, t, 1) - a, cornerPosition(s, t, 2) - a);
}

// The same in double, for deciding degeneracy before fitting: corners at +-3e38 are floats
// whose differences are not.
glm::dvec3 areaNormalInDouble(const TriangleSoup& s, std::size_t t) {
    const glm::dvec3 a(cornerPosition(s, t, 0));
    return glm::cross(glm::dvec3(cornerPosition(s, t, 1)) - a,
                      glm::dvec3(cornerPosition(s, t, 2)) - a);
}

// The length in double: a float one squares the components, which overflows for a triangle
// of edge 5e9 and underflows to zero for one of edge 1e-12.
glm::vec3 unitOr(const glm::vec3& v, const glm::vec3& fallback) {
    const glm::dvec3 d(v);
    const double len = glm::length(d);
    return len > 0.0 && std::isfinite(len) ? glm::vec3(d / len) : fallback;
}

// Triangles around each position, as compressed rows: the triangles of position p are
// incident[start[p] .. start[p + 1]).
struct Incidence {
    std::vector<std::uint32_t> start;
    std::vector<std::uint32_t> incident;
};
Incidence incidence(const TriangleSoup& s) {
    Incidence in;
    in.start.assign(s.positions.size() + 1, 0);
    for (std::uint32_t p : s.triangles) ++in.start[p + 1];
    std::partial_sum(in.start.begin(), in.start.end(), in.start.begin());
    in.incident.resize(s.triangles.size());
    std::vector<std::uint32_t> fill(in.start.begin(), in.start.end() - 1);
    for (std::size_t c = 0; c < s.triangles.size(); ++c) {
        in.incident[fill[s.triangles[c]]++] = static_cast<std::uint32_t>(c / 3);
    }
    return in;
}

// The angle of triangle t at the corner on position p.
float cornerAngle(const TriangleSoup& s, std::size_t t, std::uint32_t p) {
    int k = 0;
    while (k < 2 && s.triangles[t * 3 + static_cast<std::size_t>(k)] != p) ++k;
    const glm::vec3 a = cornerPosition(s, t, k);
    const glm::vec3 e1 = cornerPosition(s, t, (k + 1) % 3) - a;
    const glm::vec3 e2 = cornerPosition(s, t, (k + 2) % 3) - a;
    const float d = glm::length(e1) * glm::length(e2);
    if (!(d > 0.0f)) return 0.0f;
    return std::acos(std::clamp(glm::dot(e1, e2) / d, -1.0f, 1.0f));
}

// Positions with at most this many faces are smoothed exactly, corner by corner.
constexpr std::uint32_t kExactValence = 64;

// Corner normals by smoothing, 3 a triangle.
std::vector<glm::vec3> smoothCornerNormals(const TriangleSoup& s, float creaseDegrees) {
    const std::size_t n = s.triangleCount();
    std::vector<glm::vec3> faceUnit(n);
    std::vector<float> faceArea(n);
    for (std::size_t t = 0; t < n; ++t) {
        const glm::vec3 an = areaNormal(s, t);
        faceUnit[t] = unitOr(an, glm::vec3(0.0f, 1.0f, 0.0f));
        faceArea[t] = 0.5f * glm::length(an);
    }
    const Incidence in = incidence(s);
    const float cosCrease = std::cos(glm::radians(std::clamp(creaseDegrees, 0.0f, 180.0f)));
    auto sumAround = [&](std::uint32_t p, const glm::vec3& own, std::size_t ownFace) {
        glm::vec3 sum(0.0f);
        for (std::uint32_t i = in.start[p]; i < in.start[p + 1]; ++i) {
            const std::uint32_t u = in.incident[i];
            // The corner's own face always counts; a neighbour only within the crease angle.
            if (u != ownFace && glm::dot(own, faceUnit[u]) < cosCrease) continue;
            sum += faceUnit[u] * (faceArea[u] * cornerAngle(s, u, p));
        }
        return sum;
    };
    std::vector<glm::vec3> out(s.triangles.size());
    for (std::size_t c = 0; c < s.triangles.size(); ++c) {
        const std::uint32_t p = s.triangles[c];
        if (in.start[p + 1] - in.start[p] <= kExactValence) {
            out[c] = unitOr(sumAround(p, faceUnit[c / 3], c / 3), faceUnit[c / 3]);
        }
    }
    // A position with very many faces (a big polygon's fan) would cost its valence squared:
    // there the faces are first summed into buckets by direction (about 7 degrees wide, at
    // most a few hundred), in one pass; each bucket then adds up the buckets within the crease
    // of its own direction. The crease is decided per bucket, not per face: an approximation
    // only at such positions.
    std::vector<glm::vec3> bucketSum, bucketDir;
    std::unordered_map<FloatKey<3>, std::uint32_t, FloatKeyHash<3>> bucketOf;
    std::vector<std::uint32_t> faceBucket;
    for (std::uint32_t p = 0; p < s.positions.size(); ++p) {
        const std::uint32_t first = in.start[p], last = in.start[p + 1];
        if (last - first <= kExactValence) continue;
        bucketSum.clear();
        bucketDir.clear();
        bucketOf.clear();
        faceBucket.clear();
        for (std::uint32_t i = first; i < last; ++i) {
            const std::uint32_t t = in.incident[i];
            const glm::vec3 q = glm::round(faceUnit[t] * 8.0f);
            auto [it, fresh] =
                bucketOf.try_emplace(keyOf(q), static_cast<std::uint32_t>(bucketSum.size()));
            if (fresh) {
                bucketSum.push_back(glm::vec3(0.0f));
                bucketDir.push_back(faceUnit[t]);
            }
            bucketSum[it->second] += faceUnit[t] * (faceArea[t] * cornerAngle(s, t, p));
            faceBucket.push_back(it->second);
        }
        std::vector<glm::vec3> smoothed(bucketSum.size());
        for (std::size_t b = 0; b < bucketSum.size(); ++b) {
            glm::vec3 sum(0.0f);
            for (std::size_t o = 0; o < bucketSum.size(); ++o) {
                if (o == b || glm::dot(bucketDir[b], bucketDir[o]) >= cosCrease)
                    sum += bucketSum[o];
            }
            smoothed[b] = unitOr(sum, bucketDir[b]);
        }
        for (std::uint32_t i = first; i < last; ++i) {
            const std::uint32_t t = in.incident[i];
            for (int k = 0; k < 3; ++k) {
                if (s.triangles[t * 3 + static_cast<std::size_t>(k)] == p) {
                    out[t * 3 + static_cast<std::size_t>(k)] = smoothed[faceBucket[i - first]];
                }
            }
        }
    }
    return out;
}

// A mesh whose corner c has normal normals[c]; vertices equal in position index and normal are
// shared.
// Triangle groups from an id per corner: triangles whose corners share an id are one group.
std::vector<std::uint32_t> groupsOfCorners(const std::vector<std::uint32_t>& ids,
                                           std::size_t idCount) {
    const std::size_t n = ids.size() / 3;
    std::vector<std::uint32_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0u);
    auto find = [&](std::uint32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    };
    std::vector<std::uint32_t> owner(idCount, UINT32_MAX);
    for (std::size_t c = 0; c < ids.size(); ++c) {
        const auto t = static_cast<std::uint32_t>(c / 3);
        std::uint32_t& o = owner[ids[c]];
        if (o == UINT32_MAX) o = t;
        const std::uint32_t a = find(o), b = find(t);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
    std::vector<std::uint32_t> groups(n);
    for (std::uint32_t t = 0; t < n; ++t) groups[t] = find(t);
    return groups;
}

// A mesh whose corner c has normal normals[c] (and the soup's texture coordinates, if any);
// vertices equal in position index, normal and texture coordinates are shared.
Mesh meshFromCorners(const TriangleSoup& s, const std::vector<glm::vec3>& normals) {
    Mesh m;
    m.indices.reserve(s.triangles.size());
    const bool uvs = s.cornerUvs.size() == s.triangles.size() && !s.cornerUvs.empty();
    // The lit vertices (position and normal): the groups join triangles that share one, so a
    // texture seam, which splits a vertex whose lighting is continuous, splits no group.
    std::unordered_map<FloatKey<4>, std::uint32_t, FloatKeyHash<4>> lit;
    lit.reserve(s.positions.size() * 2);
    std::unordered_map<FloatKey<3>, std::uint32_t, FloatKeyHash<3>> textured;
    if (uvs) textured.reserve(s.positions.size() * 2);
    std::vector<std::uint32_t> litIds;
    if (uvs) litIds.reserve(s.triangles.size());
    for (std::size_t c = 0; c < s.triangles.size(); ++c) {
        const glm::vec3& nrm = normals[c];
        const FloatKey<4> key{{s.triangles[c], bitsOf(nrm.x), bitsOf(nrm.y), bitsOf(nrm.z)}};
        if (!uvs) {
            auto [it, fresh] = lit.try_emplace(key, static_cast<std::uint32_t>(m.vertices.size()));
            if (fresh) m.vertices.push_back({s.positions[s.triangles[c]], nrm});
            m.indices.push_back(it->second);
            continue;
        }
        const auto litId =
            lit.try_emplace(key, static_cast<std::uint32_t>(lit.size())).first->second;
        litIds.push_back(litId);
        const glm::vec2& uv = s.cornerUvs[c];
        const FloatKey<3> vkey{{litId, bitsOf(uv.x), bitsOf(uv.y)}};
        auto [it, fresh] =
            textured.try_emplace(vkey, static_cast<std::uint32_t>(m.vertices.size()));
        if (fresh) {
            m.vertices.push_back({s.positions[s.triangles[c]], nrm});
            m.uvs.push_back(uv);
        }
        m.indices.push_back(it->second);
    }
    if (uvs) {
        m.groups = groupsOfCorners(litIds, lit.size());
    } else {
        computeGroups(m, true);  // positions are welded, so equal vertices are one index
    }
    return m;
}

}  // namespace

Bounds boundsOf(std::span<const Vertex> vertices) {
    if (vertices.empty()) return {};
    Bounds b{vertices[0].position, vertices[0].position};
    for (const Vertex& v : vertices) {
        b.min = glm::min(b.min, v.position);
        b.max = glm::max(b.max, v.position);
    }
    return b;
}

Mesh meshFromTriangles(std::span<const Vertex> triangles, std::span<const glm::vec2> uvs) {
    Mesh m;
    m.vertices.assign(triangles.begin(), triangles.end());
    m.uvs.assign(uvs.begin(), uvs.end());
    m.indices.resize(triangles.size());
    std::iota(m.indices.begin(), m.indices.end(), 0u);
    computeGroups(m);
    return m;
}

void computeGroups(Mesh& m, bool uniqueVertices) {
    // Union-find over triangles; vertices with equal values count as one vertex, so the chapter's
    // unindexed cube still has six groups.
    const std::size_t n = m.triangleCount();
    std::vector<std::uint32_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0u);
    auto find = [&](std::uint32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    };
    std::unordered_map<FloatKey<6>, std::uint32_t, FloatKeyHash<6>> owner;
    std::vector<std::uint32_t> vertexOwner(m.vertices.size(), UINT32_MAX);
    for (std::size_t c = 0; c < m.indices.size(); ++c) {
        const auto t = static_cast<std::uint32_t>(c / 3);
        std::uint32_t& o = vertexOwner[m.indices[c]];
        if (o == UINT32_MAX && uniqueVertices) {
            o = t;
        } else if (o == UINT32_MAX) {
            const Vertex& v = m.vertices[m.indices[c]];
            const FloatKey<3> p = keyOf(v.position);
            const FloatKey<3> q = keyOf(v.normal);
            o = owner
                    .try_emplace(
                        {{p.bits[0], p.bits[1], p.bits[2], q.bits[0], q.bits[1], q.bits[2]}}, t)
                    .first->second;
        }
        const std::uint32_t a = find(o), b = find(t);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
    m.groups.resize(n);
    for (std::uint32_t t = 0; t < n; ++t) m.groups[t] = find(t);
}

void weldPositions(TriangleSoup& s) {
    std::unordered_map<FloatKey<3>, std::uint32_t, FloatKeyHash<3>> first;
    first.reserve(s.positions.size());
    std::vector<std::uint32_t> remap(s.positions.size());
    std::vector<glm::vec3> kept;
    kept.reserve(s.positions.size());
    for (std::size_t i = 0; i < s.positions.size(); ++i) {
        auto [it, fresh] =
            first.try_emplace(keyOf(s.positions[i]), static_cast<std::uint32_t>(kept.size()));
        if (fresh) kept.push_back(s.positions[i]);
        remap[i] = it->second;
    }
    for (std::uint32_t& p : s.triangles) p = remap[p];
    s.positions = std::move(kept);
}

std::size_t dropDegenerate(TriangleSoup& s) {
    std::size_t kept = 0, dropped = 0;
    const bool normals = !s.cornerNormals.empty();
    const bool uvs = !s.cornerUvs.empty();
    for (std::size_t t = 0; t < s.triangleCount(); ++t) {
        const std::uint32_t* c = &s.triangles[t * 3];
        // A triangle has no area when its cross product is zero or not finite. Squared in
        // double: in float, edges of 5e9 overflowed and edges of 1e-12 underflowed, and valid
        // meshes of those sizes were refused as all degenerate.
        const glm::dvec3 an = areaNormalInDouble(s, t);
        const double area2 = glm::dot(an, an);
        if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2] || !(area2 > 0.0) ||
            !std::isfinite(area2)) {
            ++dropped;
            continue;
        }
        std::copy(c, c + 3, &s.triangles[kept * 3]);
        if (normals) std::copy_n(&s.cornerNormals[t * 3], 3, &s.cornerNormals[kept * 3]);
        if (uvs) std::copy_n(&s.cornerUvs[t * 3], 3, &s.cornerUvs[kept * 3]);
        ++kept;
    }
    s.triangles.resize(kept * 3);
    if (normals) s.cornerNormals.resize(kept * 3);
    if (uvs) s.cornerUvs.resize(kept * 3);
    return dropped;
}

namespace {
// The bounding box in double: in float, vertices at +-3e38 made an extent of infinity, a scale
// of zero, and a mesh fitted to a point that rendered as background.
std::pair<glm::dvec3, glm::dvec3> boundsOf(const TriangleSoup& s) {
    glm::dvec3 lo(s.positions[0]), hi(s.positions[0]);
    for (const glm::vec3& p : s.positions) {
        lo = glm::min(lo, glm::dvec3(p));
        hi = glm::max(hi, glm::dvec3(p));
    }
    return {lo, hi};
}
}  // namespace

void fitToUnitCube(TriangleSoup& s) {
    if (s.positions.empty()) return;
    const auto [lo, hi] = boundsOf(s);
    const glm::dvec3 centre = 0.5 * (lo + hi);
    const glm::dvec3 extent = hi - lo;
    const double largest = std::max({extent.x, extent.y, extent.z});
    const double scale = largest > 0.0 ? 1.0 / largest : 1.0;
    for (glm::vec3& p : s.positions) p = glm::vec3((glm::dvec3(p) - centre) * scale);
}

bool hasAllNormals(const TriangleSoup& s) {
    if (s.cornerNormals.size() != s.triangles.size()) return false;
    return std::none_of(s.cornerNormals.begin(), s.cornerNormals.end(),
                        [](const glm::vec3& n) { return n == glm::vec3(0.0f); });
}

Mesh meshWithOwnNormals(const TriangleSoup& s, float creaseDegrees) {
    if (hasAllNormals(s)) {
        std::vector<glm::vec3> normals(s.cornerNormals.size());
        for (std::size_t c = 0; c < normals.size(); ++c) {
            // The file's normal is lit as given but made unit length, as the shader does.
            normals[c] = unitOr(s.cornerNormals[c], glm::vec3(0.0f, 1.0f, 0.0f));
        }
        return meshFromCorners(s, normals);
    }
    std::vector<glm::vec3> normals = smoothCornerNormals(s, creaseDegrees);
    for (std::size_t c = 0; c < s.cornerNormals.size() && c < normals.size(); ++c) {
        if (s.cornerNormals[c] != glm::vec3(0.0f))
            normals[c] = unitOr(s.cornerNormals[c], normals[c]);
    }
    return meshFromCorners(s, normals);
}

Mesh flatMesh(const TriangleSoup& s) {
    std::vector<glm::vec3> normals(s.triangles.size());
    for (std::size_t t = 0; t < s.triangleCount(); ++t) {
        const glm::vec3 n = unitOr(areaNormal(s, t), glm::vec3(0.0f, 1.0f, 0.0f));
        normals[t * 3] = normals[t * 3 + 1] = normals[t * 3 + 2] = n;
    }
    return meshFromCorners(s, normals);
}

Mesh smoothMesh(const TriangleSoup& s, float creaseDegrees) {
    return meshFromCorners(s, smoothCornerNormals(s, creaseDegrees));
}

Mesh buildMesh(TriangleSoup soup, const MeshSpec& spec, const std::string& name) {
    if (soup.triangleCount() == 0) throw MeshError(name + ": holds no triangles");
    weldPositions(soup);
    const std::size_t skipped = dropDegenerate(soup);
    if (soup.triangleCount() == 0) {
        throw MeshError(name + ": holds no triangles with an area (" + std::to_string(skipped) +
                        " degenerate)");
    }
    if (spec.shape == MeshShape::File && spec.fit) {
        fitToUnitCube(soup);
    } else if (spec.shape == MeshShape::File) {
        // Unfitted, the model matrix and the shaders work in float: an extent past float's
        // range is infinity there, and nothing would be drawn.
        const auto [lo, hi] = boundsOf(soup);
        const glm::dvec3 extent = hi - lo;
        if (std::max({extent.x, extent.y, extent.z}) > static_cast<double>(FLT_MAX) / 4) {
            throw MeshError(name +
                            ": the mesh is too large for float arithmetic unfitted "
                            "(extent past 8.5e37); fit it into the unit cube (--fit on)");
        }
    }
    Mesh m;
    switch (spec.normals) {
        case MeshNormals::Auto:
            m = hasAllNormals(soup) ? meshWithOwnNormals(soup, spec.creaseDegrees)
                                    : smoothMesh(soup, spec.creaseDegrees);
            break;
        case MeshNormals::File:
            m = meshWithOwnNormals(soup, spec.creaseDegrees);
            break;
        case MeshNormals::Flat:
            m = flatMesh(soup);
            break;
        case MeshNormals::Smooth:
            m = smoothMesh(soup, spec.creaseDegrees);
            break;
    }
    m.skippedTriangles = skipped;
    return m;
}

TriangleSoup soupFromTriangles(std::span<const Vertex> triangles, std::span<const glm::vec2> uvs) {
    TriangleSoup s;
    s.positions.reserve(triangles.size());
    for (const Vertex& v : triangles) {
        s.triangles.push_back(static_cast<std::uint32_t>(s.positions.size()));
        s.positions.push_back(v.position);
        s.cornerNormals.push_back(v.normal);
    }
    s.cornerUvs.assign(uvs.begin(), uvs.end());
    weldPositions(s);
    return s;
}

}  // namespace phonglab
