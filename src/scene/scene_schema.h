// The scene's schema: every parameter described once. The command line, scene files, the copy
// command, the lab's panel and the bad-value tests are all made from these tables, and no limit
// or default is written anywhere else.
#pragma once

#include <span>
#include <string_view>

#include "scene/parameter.h"
#include "scene/scene.h"

namespace phonglab {

template <typename Owner>
struct Param {
    ParamSpec spec;
    ValueRef (*bind)(Owner&);
    std::string_view group = {};      // for Scene: "" (top level), "camera" or "shading"
    unsigned kinds = kAllLightKinds;  // for Light: the kinds that have it (bit per LightKind)
};

// Reading a const owner through the same tables: the reference is only read.
template <typename Owner>
ValueRef bindConst(const Param<Owner>& p, const Owner& owner) {
    return p.bind(const_cast<Owner&>(owner));
}

std::span<const Param<Scene>> sceneParams();
std::span<const Param<Light>> lightParams();
std::span<const Param<MaterialSpec>> materialParams();
std::span<const Param<Object>> objectParams();
// --material NAME and a materials element's "material": an entry of the Materials chapter's
// table (scene/material_table.h), applied to the material rather than stored: its choices are
// the table's names.
const ParamSpec& tableMaterialSpec();

constexpr bool hasKey(const Param<Light>& p, LightKind k) {
    return (p.kinds >> static_cast<unsigned>(k)) & 1u;
}

// The lists' sizes.
inline constexpr std::size_t kMaxMaterials = 256;
inline constexpr std::size_t kMaxObjects = 100000;

// The value in `defaults` when the parameter is not given, as command-line text.
template <typename Owner>
std::string defaultText(const Param<Owner>& p) {
    static const Owner defaults{};
    return toText(p.spec, bindConst(p, defaults));
}

}  // namespace phonglab
