# What makes the build fast on a small machine: precompiled headers, unity batches, and ccache
# where it is installed. Measured in docs/PERFORMANCE.md ("Build and CI").

# Precompiled headers: the standard library and the header-only libraries that most files include
# (nlohmann-json through scene/parameter.h, GLM, GoogleTest in every test), parsed once per
# target instead of once per file. CLI11 is left out on purpose: its namespace-scope validator
# objects are compiled into every file that sees the header (7 s more for a 50-line file).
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

# ccache, when installed, for a developer's rebuilds (a cold build, CI's, gains nothing from it).
# With precompiled headers it needs to be told that their defines and time stamps are fine.
find_program(PHONGLAB_CCACHE ccache)
if(PHONGLAB_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER
      ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
      ${PHONGLAB_CCACHE})
endif()
