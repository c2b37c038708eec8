// The CPU reference renderer: ray casts a Scene and shades it with the C++ lighting terms.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "geometry/vertex.h"
#include "image/image.h"
#include "scene/scene.h"

namespace phonglab {

// What a pixel centre's ray hit first.
enum class SurfaceObject : std::uint8_t { Background = 0, LitObject = 1, LightCube = 2 };

struct SurfaceId {
    SurfaceObject object = SurfaceObject::Background;
    // One smooth surface is one face (0); on a faceted mesh (the cube), triangles with the same
    // stored normal form one face; with flat shading on a smooth mesh every triangle is one.
    std::uint16_t face = 0;
    friend bool operator==(const SurfaceId&, const SurfaceId&) = default;
};

struct ReferenceImage {
    Image color;
    std::vector<SurfaceId> surfaces;  // width * height, rows top first like color
    const SurfaceId& surfaceAt(int x, int y) const {
        return surfaces[static_cast<std::size_t>(y) * color.width() + x];
    }
};

// Renders scene at scene.width x scene.height. For each pixel centre it casts the ray through
// the same view and projection as GL, takes the nearest front-facing triangle between the near
// and far planes, interpolates with the hit's barycentrics (which is what perspective-correct
// rasterization computes) and shades with phong_terms. Gouraud shades the three vertices and
// interpolates their colours; flat takes the normal from the cross product of the edges.
// `object` is the lit mesh (meshVertices(scene.mesh) for what the renderer draws); the light
// source is always the cube.
ReferenceImage renderReference(const Scene& scene, std::span<const Vertex> object);
// The same for the scene's own mesh.
ReferenceImage renderReference(const Scene& scene);

}  // namespace phonglab
