// The scene as a URL query: the web page's parameters are the command line's scene flags
// without their dashes (`?camera=0,0,3&shading=gouraud`), checked by the same schema.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "scene/scene.h"

namespace phonglab {

// A parameter the scene did not take, and why, in the command line's words.
struct QueryError {
    std::string parameter;  // as written in the query ("shininess")
    std::string message;    // "--shininess \"-3\": expected a number in (0, 4096]"
};

struct QueryScene {
    Scene scene;  // the default scene with every parameter that was accepted
    std::vector<QueryError> errors;
    // The parameters named in `pageKeys` (the page's own: hide-panel), with their values.
    std::vector<std::pair<std::string, std::string>> page;
};

// `query` with or without its leading '?'; '+' and %XX decoded. A bad parameter is reported and
// left out, the others still apply: a value that is wrong alone (a shininess of -3, an unknown
// name, with the nearest real one), or one that breaks the scene with the others (a camera on
// its target), which leaves out the later of those that do. Never throws for what a URL holds.
QueryScene sceneFromQuery(std::string_view query, std::span<const std::string_view> pageKeys = {});

// The query that gives `scene` back (its flags that differ from the default, flagsFor's), or
// empty when flags cannot say it (several objects or materials).
std::string queryFor(const Scene& scene);

// %XX and '+' decoded; a malformed escape is kept as written.
std::string percentDecode(std::string_view text);
// Everything but letters, digits and -_.~,: escaped.
std::string percentEncode(std::string_view text);

}  // namespace phonglab
