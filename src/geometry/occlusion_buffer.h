// A coarse, conservative depth buffer on the CPU: drawn objects' triangles go in as occluders,
// and an object whose bounding sphere is wholly behind them need not be drawn at all.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace phonglab {

// Each cell holds a view depth (distance along the view axis) such that every ray through any
// point of the cell meets an occluder no farther than that: a cell is only written where an
// occluder's outline covers all of it, with the occluder's farthest point. So a sphere is
// reported hidden only when it is, whatever the order the occluders come in. An occluder is a
// closed convex object the renderer really draws: its outline on screen is the convex hull of
// its projected points, and every pixel inside it shows one of its front faces (the diagonal
// of a square split into triangles would otherwise leave a line of cells covered by neither).
struct Mesh;

// The distinct vertex positions of a mesh that can be an occluder: closed (every edge between
// exactly two triangles) and convex, with at most maxPoints positions; empty otherwise.
std::vector<glm::vec3> convexOccluderPoints(const Mesh& mesh, std::size_t maxPoints);

class OcclusionBuffer {
  public:
    // Clears to "nothing in front" for a viewport of viewportWidth x viewportHeight pixels,
    // one cell per `cellPixels` square of them, seen through `projection` (a perspective one).
    void reset(int viewportWidth, int viewportHeight, int cellPixels, const glm::mat4& projection);

    // Adds a closed convex object drawn this frame, given by its points in view space (its
    // vertices); left out if any point is not in front of the near plane.
    void addConvex(std::span<const glm::vec3> viewSpacePoints);

    // Whether a sphere (its view-space centre and radius) may be seen: false only when every
    // cell its screen rectangle touches has an occluder nearer than the sphere's nearest point.
    bool maySee(const glm::vec3& viewCentre, float radius) const;
    // The same for a box given by its eight corners in view space (an object's own bounds,
    // turned with it: tighter than its sphere).
    bool maySeeBox(std::span<const glm::vec3, 8> viewCorners) const;

    int width() const { return width_; }
    int height() const { return height_; }
    // Cell (x, y), y up as in GL; for tests.
    float depthAt(int x, int y) const { return depth_[static_cast<std::size_t>(y * width_ + x)]; }

  private:
    // Whether every cell of the rectangle [lo, hi] (in cells) is nearer than `nearest`.
    bool covered(const glm::vec2& lo, const glm::vec2& hi, float nearest) const;
    // A view-space point in cell coordinates (x, y from the bottom-left corner of the viewport).
    glm::vec2 toCells(const glm::vec3& p) const;

    int width_ = 0;
    int height_ = 0;
    glm::mat4 projection_{1.0f};
    float nearPlane_ = 0.0f;
    std::vector<float> depth_;
    // Kept from object to object, so that adding one allocates nothing.
    std::vector<glm::vec2> projected_, hull_;
    std::vector<glm::vec3> edges_;
    std::vector<std::uint8_t> cornerRows_;
};

}  // namespace phonglab
