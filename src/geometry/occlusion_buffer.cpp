// The occlusion buffer's coverage and depth: a conservative software rasterizer.
#include "geometry/occlusion_buffer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <map>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "geometry/mesh.h"

namespace phonglab {

namespace {
constexpr float kNothing = std::numeric_limits<float>::infinity();

float cross2(const glm::vec2& a, const glm::vec2& b, const glm::vec2& p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}
}  // namespace

std::vector<glm::vec3> convexOccluderPoints(const Mesh& mesh, std::size_t maxPoints) {
    auto less = [](const glm::vec3& a, const glm::vec3& b) {
        return a.x < b.x || (a.x == b.x && (a.y < b.y || (a.y == b.y && a.z < b.z)));
    };
    std::map<glm::vec3, std::uint32_t, decltype(less)> ids(less);
    std::vector<std::uint32_t> corner;  // each index's position id
    for (const std::uint32_t i : mesh.indices) {
        const auto [it, added] =
            ids.try_emplace(mesh.vertices[i].position, static_cast<std::uint32_t>(ids.size()));
        if (ids.size() > maxPoints) return {};
        corner.push_back(it->second);
    }
    std::vector<glm::vec3> points(ids.size());
    for (const auto& [p, id] : ids) points[id] = p;
    // Closed: each edge is shared by exactly two triangles.
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
    for (std::size_t t = 0; t + 2 < corner.size(); t += 3) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = corner[t + static_cast<std::size_t>(k)];
            const std::uint32_t b = corner[t + static_cast<std::size_t>((k + 1) % 3)];
            ++edges[std::minmax(a, b)];
        }
    }
    if (edges.empty()) return {};
    for (const auto& [edge, count] : edges) {
        if (count != 2) return {};
    }
    // Convex: no point in front of any triangle's plane.
    for (std::size_t t = 0; t + 2 < corner.size(); t += 3) {
        const glm::vec3 a = points[corner[t]], b = points[corner[t + 1]], c = points[corner[t + 2]];
        const glm::vec3 n = glm::cross(b - a, c - a);
        const float size = glm::length(n);
        if (size == 0.0f) continue;
        for (const glm::vec3& p : points) {
            if (glm::dot(n, p - a) > 1e-4f * size) return {};
        }
    }
    return points;
}

void OcclusionBuffer::reset(int viewportWidth, int viewportHeight, int cellPixels,
                            const glm::mat4& projection) {
    width_ = std::max(1, (viewportWidth + cellPixels - 1) / cellPixels);
    height_ = std::max(1, (viewportHeight + cellPixels - 1) / cellPixels);
    projection_ = projection;
    // glm::perspective: z_clip = m22 z + m32 and w = -z, so z_ndc = -1 at z = -m32 / (m22 - 1).
    nearPlane_ = projection[3][2] / (projection[2][2] - 1.0f);
    depth_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), kNothing);
}

glm::vec2 OcclusionBuffer::toCells(const glm::vec3& p) const {
    const glm::vec4 clip = projection_ * glm::vec4(p, 1.0f);
    const glm::vec2 ndc(clip.x / clip.w, clip.y / clip.w);
    return {(ndc.x + 1.0f) * 0.5f * static_cast<float>(width_),
            (ndc.y + 1.0f) * 0.5f * static_cast<float>(height_)};
}

void OcclusionBuffer::addConvex(std::span<const glm::vec3> points) {
    if (points.size() < 3) return;
    float farthest = 0.0f;
    projected_.clear();
    for (const glm::vec3& p : points) {
        // A point at or behind the near plane would be clipped by GL: left out (leaving an
        // occluder out is always safe).
        if (-p.z <= nearPlane_) return;
        farthest = std::max(farthest, -p.z);
        projected_.push_back(toCells(p));
    }
    // The outline: the convex hull, counter-clockwise (Andrew's monotone chain).
    std::sort(projected_.begin(), projected_.end(), [](const glm::vec2& a, const glm::vec2& b) {
        return a.x < b.x || (a.x == b.x && a.y < b.y);
    });
    hull_.clear();
    for (int pass = 0; pass < 2; ++pass) {
        const std::size_t start = hull_.size();
        for (const glm::vec2& p : projected_) {
            while (hull_.size() >= start + 2 &&
                   cross2(hull_[hull_.size() - 2], hull_.back(), p) <= 0.0f) {
                hull_.pop_back();
            }
            hull_.push_back(p);
        }
        hull_.pop_back();  // the last point begins the other chain
        std::reverse(projected_.begin(), projected_.end());
    }
    if (hull_.size() < 3) return;

    glm::vec2 lo = hull_[0], hi = hull_[0];
    for (const glm::vec2& p : hull_) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const int x0 = std::max(0, static_cast<int>(std::floor(lo.x)));
    const int y0 = std::max(0, static_cast<int>(std::floor(lo.y)));
    const int x1 = std::min(width_ - 1, static_cast<int>(std::floor(hi.x)));
    const int y1 = std::min(height_ - 1, static_cast<int>(std::floor(hi.y)));
    // Each edge as a x + b y + c > 0 inside; a cell is covered whole when its four corners
    // are inside, so each corner is tested once and kept for the next row.
    edges_.clear();
    for (std::size_t i = 0; i < hull_.size(); ++i) {
        const glm::vec2 p = hull_[i], q = hull_[(i + 1) % hull_.size()];
        edges_.emplace_back(p.y - q.y, q.x - p.x, p.x * q.y - p.y * q.x);
    }
    if (x0 > x1 || y0 > y1) return;  // wholly off the viewport
    const auto columns = static_cast<std::size_t>(x1 - x0 + 2);
    cornerRows_.assign(2 * columns, 0);
    auto row = [&](int y, std::uint8_t* out) {
        const auto fy = static_cast<float>(y);
        for (int x = x0; x <= x1 + 1; ++x) {
            const auto fx = static_cast<float>(x);
            bool in = true;
            for (const glm::vec3& e : edges_) in = in && e.x * fx + e.y * fy + e.z > 0.0f;
            out[x - x0] = in ? 1 : 0;
        }
    };
    std::uint8_t* below = cornerRows_.data();
    std::uint8_t* above = below + columns;
    row(y0, below);
    for (int y = y0; y <= y1; ++y) {
        row(y + 1, above);
        for (int x = x0; x <= x1; ++x) {
            const auto i = static_cast<std::size_t>(x - x0);
            if (below[i] & below[i + 1] & above[i] & above[i + 1]) {
                float& d = depth_[static_cast<std::size_t>(y * width_ + x)];
                d = std::min(d, farthest);
            }
        }
        std::swap(below, above);
    }
}

// A margin of 1/1000 of the depth: GL's depth buffer has finite precision, and a surface only
// just behind an occluder might still win a pixel or two there.
constexpr float kDepthMargin = 1.0f - 1e-3f;

bool OcclusionBuffer::maySee(const glm::vec3& centre, float radius) const {
    std::array<glm::vec3, 8> corners;
    for (int i = 0; i < 8; ++i) {
        corners[static_cast<std::size_t>(i)] =
            centre +
            radius * glm::vec3(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f);
    }
    return maySeeBox(corners);
}

bool OcclusionBuffer::maySeeBox(std::span<const glm::vec3, 8> corners) const {
    float nearest = kNothing;
    for (const glm::vec3& p : corners) nearest = std::min(nearest, -p.z);
    if (nearest <= nearPlane_) return true;
    // The box is wholly in front of the camera, so its projection lies within its corners'.
    glm::vec2 lo(kNothing), hi(-kNothing);
    for (const glm::vec3& p : corners) {
        const glm::vec2 q = toCells(p);
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    }
    return !covered(lo, hi, nearest * kDepthMargin);
}

bool OcclusionBuffer::covered(const glm::vec2& lo, const glm::vec2& hi, float nearest) const {
    const int x0 = std::max(0, static_cast<int>(std::floor(lo.x)));
    const int y0 = std::max(0, static_cast<int>(std::floor(lo.y)));
    const int x1 = std::min(width_ - 1, static_cast<int>(std::floor(hi.x)));
    const int y1 = std::min(height_ - 1, static_cast<int>(std::floor(hi.y)));
    if (x0 > x1 || y0 > y1) return false;  // off the viewport: the frustum decides
    for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
            if (!(depth_[static_cast<std::size_t>(y * width_ + x)] < nearest)) return false;
        }
    }
    return true;
}

}  // namespace phonglab
