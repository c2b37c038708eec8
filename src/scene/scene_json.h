// The scene file's JSON: every value from the schema, written in a fixed layout and read back
// with each error naming the JSON path.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "scene/scene.h"

namespace phonglab {

inline constexpr const char* kSceneFormat = "phonglab-scene";
inline constexpr int kSceneVersion = 1;

// The complete scene, defaults included, as a JSON document.
nlohmann::ordered_json sceneToJson(const Scene& scene);
// That document as text: one key per line at the top, lists one element per line. Saving,
// loading and saving again gives the same bytes.
std::string sceneJsonText(const Scene& scene);

// The scene a document describes, on top of the defaults (omitted keys keep them). Throws
// UsageError "LABEL: /json/path: expected ..., got ..." for the first thing that is wrong.
Scene sceneFromJson(const nlohmann::json& doc, const std::string& label);

}  // namespace phonglab
