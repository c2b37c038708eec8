// The verdicts: the reference drawn of each scene, the learner's image held to it.
#include "exercise/verdicts.h"

#include <algorithm>
#include <cstdlib>

#include "exercise/constant_fit.h"
#include "exercise/expected_scene.h"
#include "reference/reference_check.h"
#include "reference/reference_renderer.h"

namespace phonglab {

namespace {

// `yours` with each channel that is one step off the reference at a rounding tie of the exact
// value (ReferenceImage::ties) set to the reference's: either neighbour is right there.
Image withTiesForgiven(Image mine, const ReferenceImage& ref) {
    for (int y = 0; y < mine.height(); ++y) {
        for (int x = 0; x < mine.width(); ++x) {
            const std::uint8_t t = ref.ties[static_cast<std::size_t>(y) * mine.width() + x];
            if (t == 0) continue;
            Rgba8& p = mine.at(x, y);
            const Rgba8 q = ref.color.at(x, y);
            std::uint8_t* pc[3] = {&p.r, &p.g, &p.b};
            const std::uint8_t qc[3] = {q.r, q.g, q.b};
            for (int ch = 0; ch < 3; ++ch) {
                if (((t >> ch) & 1u) && std::abs(int(*pc[ch]) - int(qc[ch])) == 1) *pc[ch] = qc[ch];
            }
        }
    }
    return mine;
}

}  // namespace

std::vector<SceneVerdict> verdicts(Exercise e, const std::vector<BatteryScene>& battery,
                                   const std::vector<Image>& yours, const LearnerConstants& c,
                                   Mistake mistake, std::vector<Image>* expected, SceneSlip slip,
                                   bool coarseWeights) {
    std::vector<SceneVerdict> out;
    for (std::size_t i = 0; i < battery.size(); ++i) {
        Scene scene = expectedScene(e, battery[i], c, mistake);
        if (slip != nullptr) slip(scene);
        const ReferenceImage ref = renderReference(scene);
        const ReferenceComparison cmp =
            compareWithReference(withTiesForgiven(yours.at(i), ref), ref, coarseWeights);
        SceneVerdict v;
        v.name = battery[i].name;
        v.passed = v.matched = withinSpine(cmp);
        v.max = cmp.object.maxDiff;
        v.mean = cmp.object.worstMean();
        v.worstX = cmp.object.worstX;
        v.worstY = cmp.object.worstY;
        out.push_back(v);
        if (expected != nullptr) expected->push_back(ref.color);
    }
    return out;
}

std::vector<std::size_t> failingIndices(const std::vector<SceneVerdict>& v) {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (!v[i].passed) out.push_back(i);
    }
    return out;
}

bool allPass(const std::vector<SceneVerdict>& v) {
    return std::all_of(v.begin(), v.end(), [](const SceneVerdict& s) { return s.passed; });
}

std::optional<LearnerConstants> passingAt(Exercise e, const std::vector<BatteryScene>& scenes,
                                          const std::vector<Image>& yours,
                                          const LearnerConstants& c, Mistake mistake) {
    for (const LearnerConstants& tried : {rounded(e->traits, c), c}) {
        if (allPass(verdicts(e, scenes, yours, tried, mistake, nullptr))) return tried;
    }
    return std::nullopt;
}

}  // namespace phonglab
