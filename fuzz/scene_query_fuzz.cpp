// libFuzzer target: the web page's URL query (scene/scene_query), on any bytes. It must never
// throw (a URL can hold anything), and the scene it gives must come back unchanged, with no
// errors, from the query that queryFor writes for it.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "scene/scene_query.h"

using namespace phonglab;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view query(reinterpret_cast<const char*>(data), size);
    constexpr std::string_view kPageKeys[] = {"hide-panel"};
    const QueryScene q = sceneFromQuery(query, kPageKeys);
    const std::string again = queryFor(q.scene);
    if (again.empty()) return 0;  // a scene flags cannot say
    const QueryScene back = sceneFromQuery(again, kPageKeys);
    if (!back.errors.empty() || !(back.scene == q.scene)) std::abort();
    return 0;
}
