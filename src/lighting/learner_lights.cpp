// The chapters' light structs: which of a scene's lights each is.
#include "lighting/learner_lights.h"

namespace phonglab {

std::optional<std::size_t> learnerLightIndex(const LearnerLightStruct& s, int element,
                                             std::span<const LightKind> kinds) {
    if (s.anyKind) {
        if (element == 0 && !kinds.empty()) return 0;
        return std::nullopt;
    }
    int seen = 0;
    for (std::size_t i = 0; i < kinds.size(); ++i) {
        if (kinds[i] != s.kind) continue;
        if (seen++ == element) return i;
    }
    return std::nullopt;
}

const LearnerLightStruct* learnerLightStruct(std::string_view name) {
    for (const LearnerLightStruct& s : kLearnerLightStructs) {
        if (name == s.name) return &s;
    }
    return nullptr;
}

std::string learnerLightName(std::span<const LightKind> kinds, std::size_t i) {
    if (kinds.size() <= 1) return "light";
    for (const LearnerLightStruct& s : kLearnerLightStructs) {
        if (s.anyKind) continue;
        for (int e = 0; e < s.count; ++e) {
            const std::optional<std::size_t> at = learnerLightIndex(s, e, kinds);
            if (!at) break;
            if (*at != i) continue;
            return s.count == 1 ? std::string(s.name)
                                : std::string(s.name) + "[" + std::to_string(e) + "]";
        }
    }
    return "light";
}

}  // namespace phonglab
