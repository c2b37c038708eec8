// Phong against Gouraud at each density, in GL, over the object's pixels.
#include "render/tessellation_sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "reference/reference_check.h"
#include "reference/reference_renderer.h"
#include "render/render_image.h"

namespace phonglab {

std::vector<int> sweepDensities(int from, int to) {
    std::vector<int> out;
    double d = from;
    while (static_cast<int>(std::lround(d)) < to) {
        const int n = static_cast<int>(std::lround(d));
        if (out.empty() || n > out.back()) out.push_back(n);
        d *= std::sqrt(2.0);
    }
    if (out.empty() || out.back() != to) out.push_back(to);
    return out;
}

int minDensity(MeshShape shape) {
    return shape == MeshShape::Sphere || shape == MeshShape::Torus ? 3 : 1;
}
int maxDensity(MeshShape shape) {
    return shape == MeshShape::Cube ? kMaxCubeDivisions : kMaxShapeSegments;
}

MeshSpec shapeAtDensity(MeshShape shape, int density) {
    MeshSpec s;
    s.shape = shape;
    s.segments = density;
    if (shape == MeshShape::Torus) s.minorSegments = std::max(3, density / 2);
    return s;
}

std::vector<TessellationRow> tessellationSweep(SceneRenderer& renderer, const MeshSource& meshes,
                                               const Scene& scene, MeshShape shape,
                                               const std::vector<int>& densities,
                                               const std::function<void(std::size_t)>& progress) {
    std::vector<TessellationRow> rows;
    for (std::size_t i = 0; i < densities.size(); ++i) {
        Scene phong = scene;
        MeshSpec spec = shapeAtDensity(shape, densities[i]);
        spec.normals = scene.objects[0].mesh.normals;
        spec.creaseDegrees = scene.objects[0].mesh.creaseDegrees;
        phong.objects[0].mesh = spec;
        phong.shading.evaluate = Evaluate::Fragment;
        Scene gouraud = phong;
        gouraud.shading.evaluate = Evaluate::Vertex;

        const std::shared_ptr<const Mesh> mesh = meshes(spec);
        TessellationRow row;
        row.density = densities[i];
        row.mesh = meshText(spec);
        row.vertices = mesh->vertices.size();
        row.triangles = mesh->triangleCount();
        const Image a = renderImage(renderer, phong);
        const Image b = renderImage(renderer, gouraud);
        // Which pixels show object 0: the reference's ray casts, not a colour test (a dark
        // object on a dark background would fool one), away from its outline. On the outline
        // a pixel's coverage is a rounding tie, which the two programs' vertex stages may break
        // differently: one such pixel, object in one image and background in the other, would
        // be the "max" of a dense mesh, a difference of coverage and not of Gouraud.
        const ReferenceImage where = renderReference(phong, meshes);
        const std::vector<bool> inside = interiorMask(where, SurfaceKind::Object);
        double sum = 0.0;
        for (int y = 0; y < a.height(); ++y) {
            for (int x = 0; x < a.width(); ++x) {
                const std::size_t at = static_cast<std::size_t>(y) * a.width() + x;
                if (!inside[at] || where.surfaceAt(x, y).index() != 0) continue;  // object 0 only
                const Rgba8 p = a.at(x, y), q = b.at(x, y);
                const int d =
                    std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
                sum += d;
                row.maxDifference = std::max(row.maxDifference, d);
                ++row.objectPixels;
            }
        }
        row.meanDifference =
            row.objectPixels > 0 ? sum / static_cast<double>(row.objectPixels) : 0.0;
        rows.push_back(row);
        if (progress) progress(i);
    }
    return rows;
}

}  // namespace phonglab
