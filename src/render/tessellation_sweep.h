// The Gouraud curve (exercise 4): one shape at rising densities, each drawn per fragment (Phong)
// and per vertex (Gouraud) in GL, with how far apart the two images are on the object.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "geometry/mesh.h"
#include "render/scene_renderer.h"
#include "scene/scene.h"

namespace phonglab {

struct TessellationRow {
    int density = 0;
    std::string mesh;  // "sphere:32"
    std::size_t vertices = 0;
    std::size_t triangles = 0;
    std::size_t objectPixels = 0;  // where the reference sees object 0, its outline left out
    double meanDifference = 0.0;   // per pixel, the largest channel's difference, in 1/255
    int maxDifference = 0;
};

// The densities from `from` to `to`: about 1.41 apart (each one differs from the last), both
// ends included.
std::vector<int> sweepDensities(int from, int to);

// The mesh of object 0 at a density: sphere:N, cube:N, plane:N, or torus:N,N/2 (at least 3).
MeshSpec shapeAtDensity(MeshShape shape, int density);

// The smallest and largest density a shape takes.
int minDensity(MeshShape shape);
int maxDensity(MeshShape shape);

// Every density in turn: object 0 takes the shape, and the scene is drawn twice (its shading
// with evaluate = fragment, then vertex). `progress(i)` is called after row i.
std::vector<TessellationRow> tessellationSweep(
    SceneRenderer& renderer, const MeshSource& meshes, const Scene& scene, MeshShape shape,
    const std::vector<int>& densities, const std::function<void(std::size_t)>& progress = {});

}  // namespace phonglab
