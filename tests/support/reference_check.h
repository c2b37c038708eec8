// The reference check of src/reference/reference_check.h for tests, and failure images.
#pragma once

#include <string>
#include <vector>

#include "image/image.h"
#include "image/image_compare.h"
#include "reference/reference_check.h"
#include "reference/reference_renderer.h"
#include "support/shading_shorthand.h"

namespace phonglab::test {

using phonglab::compareWithReference;
using phonglab::describe;
using phonglab::interiorMask;
using phonglab::kFlatMaxDiff;
using phonglab::kObjectTolerance;
using phonglab::ReferenceComparison;
using phonglab::Tolerance;
using phonglab::withinSpine;

// Writes NAME-actual.png, NAME-expected.png and NAME-diff.png into the artifact folder and
// returns the folder, for failure messages.
std::string writeArtifacts(const std::string& name, const Image& actual, const Image& expected,
                           const std::vector<bool>& mask = {});

}  // namespace phonglab::test
