// libFuzzer target: a scene file's text, parsed and validated; then, when it is a scene, written
// back and read again, which must give the same scene.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "io/scene_file.h"
#include "scene/scene_json.h"
#include "scene/usage_error.h"

using namespace phonglab;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    Scene scene;
    try {
        scene = parseSceneText(text, "fuzz.json");
    } catch (const UsageError&) {
        return 0;
    }
    const Scene again = parseSceneText(sceneJsonText(scene), "again.json");
    if (!(again == scene)) std::abort();
    return 0;
}
