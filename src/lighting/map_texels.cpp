// The maps' texels in place of the material's colours.
#include "lighting/map_texels.h"

namespace phonglab {

Material withMapTexels(Material m, std::uint8_t maps, const MapTexels& t, const glm::vec3& tint) {
    if ((maps & mapBit(MapSlot::Diffuse)) != 0) m.ambientColor = m.diffuseColor = t.diffuse * tint;
    if ((maps & mapBit(MapSlot::Specular)) != 0) m.specularColor = t.specular * tint;
    return m;
}

}  // namespace phonglab
