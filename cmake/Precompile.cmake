# Precompiled headers: the standard library and the header-only libraries that most files include
# (nlohmann-json through scene/parameter.h, GLM, GoogleTest in every test), parsed once per
# target instead of once per file. The measured effect is in docs/PERFORMANCE.md ("Build and CI").
# -DPHONGLAB_PCH=OFF builds without them, which also shows an include a file forgot.
option(PHONGLAB_PCH "Precompile the heavy common headers" ON)

set(PHONGLAB_PCH_COMMON
  <algorithm> <array> <cmath> <cstdint> <cstdio> <cstdlib> <filesystem> <fstream> <functional>
  <map> <memory> <optional> <span> <sstream> <stdexcept> <string> <string_view> <vector>
  <glm/vec2.hpp> <glm/vec3.hpp> <glm/vec4.hpp> <glm/mat3x3.hpp> <glm/mat4x4.hpp>
  <glm/geometric.hpp> <glm/matrix.hpp> <glm/trigonometric.hpp> <glm/gtc/matrix_transform.hpp>
  <nlohmann/json.hpp>)

# phonglab_precompile(TARGET [HEADER ...]): the common set and the target's own extra headers.
function(phonglab_precompile target)
  if(PHONGLAB_PCH)
    target_precompile_headers(${target} PRIVATE ${PHONGLAB_PCH_COMMON} ${ARGN})
  endif()
endfunction()

# phonglab_precompile_like(TARGET FROM): TARGET uses FROM's precompiled header (same flags).
function(phonglab_precompile_like target from)
  if(PHONGLAB_PCH)
    target_precompile_headers(${target} REUSE_FROM ${from})
  endif()
endfunction()

# Unity builds: a target's files compiled a few at a time as one translation unit, so the
# headers and templates they share are parsed and instantiated once per batch. A batch of 6
# keeps two cores busy on most targets. -DPHONGLAB_UNITY=OFF compiles file by file.
option(PHONGLAB_UNITY "Compile each target's files in batches (unity build)" ON)
if(PHONGLAB_UNITY)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 6)
endif()
