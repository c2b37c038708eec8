// The maps' check, for both faces.
#include "lab/map_check.h"

#include <exception>
#include <string>
#include <utility>

#include "image/map_source.h"
#include "lighting/map_texels.h"

namespace phonglab {

namespace {

std::vector<std::array<std::string, 3>> mapSources(const Scene& s) {
    std::vector<std::array<std::string, 3>> out;
    for (const MaterialSpec& m : s.materials) out.push_back(m.maps);
    return out;
}

}  // namespace

std::string mapProblem(std::size_t material, std::size_t slot, const std::string& source) {
    try {
        (void)loadMap(source);
        return {};
    } catch (const std::exception& e) {
        return "material " + std::to_string(material) + "'s " + std::string(kMapSlotNames[slot]) +
               " map " + e.what();
    }
}

void MapCheck::check(LabState& state) {
    Scene& scene = state.scene;
    const std::vector<std::array<std::string, 3>> asked = mapSources(scene);
    if (asked == good_) return;
    state.mapError.clear();
    for (std::size_t i = 0; i < asked.size(); ++i) {
        for (std::size_t k = 0; k < asked[i].size(); ++k) {
            const std::string& source = asked[i][k];
            const bool known = i < good_.size() && good_[i][k] == source;
            if (source.empty() || known) continue;
            if (std::string problem = mapProblem(i, k, source); !problem.empty()) {
                state.mapError = std::move(problem);
                scene.materials[i].maps[k] = i < good_.size() ? good_[i][k] : std::string();
            }
        }
    }
    good_ = mapSources(scene);
}

void MapCheck::accept(const Scene& scene) {
    good_ = mapSources(scene);
}

}  // namespace phonglab
