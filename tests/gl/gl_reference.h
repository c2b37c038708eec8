// One GL test's check against the CPU reference: the scene drawn by GL through render's code
// path and traced by the reference, held to the spine's thresholds, the images written for a
// person to look at when it fails.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "render/render_image.h"
#include "support/reference_check.h"

namespace phonglab::test {

// The comparison, for the caller's own expectations (how many object pixels, light cubes).
inline ReferenceComparison expectGlMatchesReference(SceneRenderer& renderer, const Scene& scene,
                                                    const std::string& name,
                                                    Image* drawn = nullptr) {
    const Image actual = renderImage(renderer, scene);
    const ReferenceImage expected = renderReference(scene);
    const ReferenceComparison c = compareWithReference(actual, expected);
    if (!withinSpine(c)) {
        const std::string dir = writeArtifacts(name, actual, expected.color);
        ADD_FAILURE() << name << ": " << describe(c) << " images in " << dir;
    }
    if (drawn != nullptr) *drawn = actual;
    return c;
}

}  // namespace phonglab::test
