# phonglab: the Phong lighting model as a lab, a headless renderer and a tested library.
cmake_minimum_required(VERSION 3.21)
project(phonglab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(PHONGLAB_WERROR "Treat compiler warnings as errors" OFF)
option(PHONGLAB_BUILD_TESTS "Build the test suite" ON)
option(PHONGLAB_BUILD_LAB "Build the interactive lab (GLFW + Dear ImGui)" ON)
option(PHONGLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PHONGLAB_FUZZ "Build the libFuzzer targets (clang)" OFF)

if(PHONGLAB_FUZZ)
  # Coverage for libFuzzer and the sanitizers on every target; the fuzz executables add the
  # fuzzer's own main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(PHONGLAB_SANITIZE)
  # Every target, the tests and the phonglab binary the CLI tests run; any undefined behaviour
  # fails the test that meets it.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# The sanitizer build's own type (the asan preset sets CMAKE_CXX_FLAGS_SANITIZE): -O1, as the
# sanitizers' authors advise, and line tables for the reports' stack traces rather than full
# debug information, which took most of that build's time with -O2 -g.

if(EMSCRIPTEN)
  # The web page (`make web`): the portable core and renderer for WebGL2, nothing else; the
  # header-only libraries come from Debian's /usr/include through links (cmake/Web.cmake), since
  # Emscripten's own system headers must not mix with the host's.
  set(PHONGLAB_BUILD_TESTS OFF)
  set(PHONGLAB_BUILD_LAB OFF)
  add_library(phonglab_warnings INTERFACE)
  target_compile_options(phonglab_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                     -Wno-sign-conversion)
  set(PHONGLAB_WEB_INCLUDE ${CMAKE_BINARY_DIR}/host-headers)
  foreach(dir glm nlohmann)
    if(NOT EXISTS /usr/include/${dir})
      message(FATAL_ERROR "/usr/include/${dir} is missing: run scripts/install-deps.sh")
    endif()
    file(MAKE_DIRECTORY ${PHONGLAB_WEB_INCLUDE})
    file(CREATE_LINK /usr/include/${dir} ${PHONGLAB_WEB_INCLUDE}/${dir} SYMBOLIC)
  endforeach()
  add_library(phonglab_glm INTERFACE)
  target_include_directories(phonglab_glm SYSTEM INTERFACE ${PHONGLAB_WEB_INCLUDE})
  target_compile_definitions(phonglab_glm INTERFACE GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
  include(cmake/EmbedShaders.cmake)
  include(cmake/BuildSpeed.cmake)  # its unity batches; the page's one target has no PCH
  add_subdirectory(src)
  return()
endif()

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(CLI11 REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)

# stb ships as a shared library on Debian (libstb.so), so nothing is compiled from headers here.
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)
add_library(phonglab_stb INTERFACE)
target_include_directories(phonglab_stb SYSTEM INTERFACE ${STB_INCLUDE_DIR})
target_link_libraries(phonglab_stb INTERFACE ${STB_LIBRARY})

add_library(phonglab_warnings INTERFACE)
target_compile_options(phonglab_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                   -Wno-sign-conversion)
if(PHONGLAB_WERROR)
  target_compile_options(phonglab_warnings INTERFACE -Werror)
endif()

# GLM is configured once for the whole project: radians everywhere, no deprecated behaviour.
add_library(phonglab_glm INTERFACE)
target_link_libraries(phonglab_glm INTERFACE glm::glm)
target_compile_definitions(phonglab_glm INTERFACE GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)

include(cmake/EmbedShaders.cmake)
include(cmake/BuildSpeed.cmake)
add_subdirectory(src)

if(PHONGLAB_FUZZ)
  add_subdirectory(fuzz)
endif()

if(PHONGLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(bench)
endif()
