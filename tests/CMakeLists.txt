# phonglab's tests: unit (no GL), gl (real EGL context on Mesa llvmpipe), cli (the real binary).
find_package(GTest REQUIRED)
include(GoogleTest)

set(PHONGLAB_ARTIFACT_DIR ${CMAKE_BINARY_DIR}/test-artifacts)

add_library(phonglab_test_support STATIC
  support/reference_check.cpp
  support/reference_cases.cpp
  support/run_process.cpp
  support/blob_obj.cpp
  support/png_bytes.cpp)
target_include_directories(phonglab_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phonglab_test_support PUBLIC phonglab_core GTest::gtest PRIVATE phonglab_warnings)
target_compile_definitions(phonglab_test_support PUBLIC
  PHONGLAB_ARTIFACT_DIR="${PHONGLAB_ARTIFACT_DIR}"
  PHONGLAB_TEST_TMP="${CMAKE_BINARY_DIR}/test-tmp"
  PHONGLAB_BINARY="$<TARGET_FILE:phonglab>"
  PHONGLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# GoogleTest is in every test file: precompiled once here, and reused by each test program.
phonglab_precompile(phonglab_test_support <gtest/gtest.h>)

# The tests' own code is built with -O1 in a Release build: what they test (the libraries and the
# phonglab binary) is built as shipped, -O3, while -O3 on gtest's and nlohmann's templates in the
# test files took a third of the build for nothing the tests measure.
function(phonglab_test_code target)
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O1>)
endfunction()
phonglab_test_code(phonglab_test_support)

# A hung test (a window that never closes) fails after a minute instead of stalling CI. Under
# the sanitizers everything runs a few times slower, and strict_string_checks makes parsing a
# line of n numbers cost n^2 (each strtod checks the rest of the line): the OBJ table's
# 100,000-vertex polygon takes 90 s there on two cores, 1.5 s without that check.
if(PHONGLAB_SANITIZE)
  set(PHONGLAB_TEST_TIMEOUT 240)
else()
  set(PHONGLAB_TEST_TIMEOUT 60)
endif()

# Each gtest case its own ctest entry, named by the case alone: NO_PRETTY_VALUES leaves out the
# "  # GetParam() = ..." suffix, which for string parameters repeated the name's last part.
# The cases are listed when ctest runs (PRE_TEST), not when the binary is linked: the docs'
# cases are the Markdown files' blocks, which change without a rebuild.
function(phonglab_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE phonglab_test_support GTest::gtest_main phonglab_warnings)
  phonglab_precompile_like(${name} phonglab_test_support)
  phonglab_test_code(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} TIMEOUT ${PHONGLAB_TEST_TIMEOUT}
                       DISCOVERY_TIMEOUT 30 DISCOVERY_MODE PRE_TEST NO_PRETTY_VALUES)
endfunction()

# A suite whose cases share one costly fixture (the web tests' browser) runs as one ctest entry,
# one process; gtest names each case, and each failing one, in the entry's output. It runs
# alone (RUN_SERIAL): Chromium and SwiftShader use every core, and beside the GL tests on two
# cores the suite took 60 s instead of 40.
function(phonglab_test_process name label timeout)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE phonglab_test_support GTest::gtest_main phonglab_warnings)
  phonglab_precompile_like(${name} phonglab_test_support)
  phonglab_test_code(${name})
  add_test(NAME ${name} COMMAND ${name} --gtest_color=no)
  set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout} RUN_SERIAL ON)
endfunction()

phonglab_test(unit_tests unit
  unit/light_terms_test.cpp
  unit/chapter_scenes_test.cpp
  unit/lobe_test.cpp
  unit/scene_file_test.cpp
  unit/material_terms_test.cpp
  unit/texture_test.cpp
  unit/normal_matrix_test.cpp
  unit/cube_test.cpp
  unit/occlusion_buffer_test.cpp
  unit/scene_flags_test.cpp
  unit/value_parsing_test.cpp
  unit/float_text_test.cpp
  unit/scene_test.cpp
  unit/reference_renderer_test.cpp
  unit/image_test.cpp
  unit/frame_stats_test.cpp
  unit/obj_reader_test.cpp
  unit/mesh_test.cpp
  unit/param_axis_test.cpp
  unit/contact_sheet_test.cpp
  unit/exercise_battery_test.cpp
  unit/exercise_table_test.cpp
  unit/architecture_test.cpp
  unit/scene_query_test.cpp
  unit/ray_scene_test.cpp
  unit/utf8_test.cpp
  unit/signal_cleanup_test.cpp
  unit/shell_word_test.cpp
  unit/frame_plan_test.cpp
  unit/normal_matrix_error_test.cpp
  unit/shader_constants_test.cpp
  unit/glsl_tree_test.cpp
  unit/glsl_printer_test.cpp)
target_link_libraries(unit_tests PRIVATE phonglab_cli phonglab_glsl)

phonglab_test(gl_tests gl
  gl/reference_match_test.cpp
  gl/renderer_properties_test.cpp
  gl/shader_error_test.cpp
  gl/scene_data_test.cpp
  gl/golden_image_test.cpp
  gl/mirrored_test.cpp
  gl/program_cache_test.cpp
  gl/render_state_test.cpp
  gl/gpu_structs_test.cpp
  gl/views_and_mistakes_test.cpp
  gl/line_analysis_test.cpp
  gl/overlays_test.cpp
  gl/mesh_match_test.cpp
  gl/many_objects_test.cpp
  gl/live_shaders_test.cpp
  gl/es_context_test.cpp
  gl/demo_scene_test.cpp
  gl/viewer_test.cpp
  gl/gamma_test.cpp
  gl/mood_scenes_test.cpp
  gl/light_colour_terms_test.cpp
  gl/material_colour_terms_test.cpp
  gl/texture_sampling_test.cpp
  gl/lighting_maps_test.cpp
  gl/learner_scenes_test.cpp)
target_link_libraries(gl_tests PRIVATE phonglab_gl)

# Its own program: it replaces operator new to count the allocations of a frame.
phonglab_test(frame_allocation_tests gl gl/frame_allocation_test.cpp
              ${PROJECT_SOURCE_DIR}/src/util/allocation_counter.cpp)
target_link_libraries(frame_allocation_tests PRIVATE phonglab_gl)

# The web page in headless Chromium (ctest -L web): only where Chromium is installed (the install
# script brings it); the page itself is built by `make web`, which `make test` runs first.
find_program(PHONGLAB_CHROMIUM NAMES chromium chromium-browser)
if(PHONGLAB_CHROMIUM)
  # Its 37 cases in one process: one Chromium for all (a browser start per case cost 290 s of
  # process time). The whole suite's limit is the per-test one times a few.
  phonglab_test_process(web_tests web 420
    web/web_page_test.cpp
    web/chromium.cpp
    web/static_server.cpp)
  target_include_directories(web_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(web_tests PRIVATE phonglab_core)
  target_compile_definitions(web_tests PRIVATE PHONGLAB_WEB_DIR="${PROJECT_SOURCE_DIR}/build/web")
  add_dependencies(web_tests phonglab)
else()
  message(STATUS "chromium not found: the web page's tests (ctest -L web) are left out")
endif()

phonglab_test(cli_tests cli
  cli/render_cli_test.cpp
  cli/compare_cli_test.cpp
  cli/explain_cli_test.cpp
  cli/mesh_cli_test.cpp
  cli/tessellation_cli_test.cpp
  cli/sweep_cli_test.cpp
  cli/animate_cli_test.cpp
  cli/input_files_cli_test.cpp
  cli/shaders_cli_test.cpp
  cli/check_cli_test.cpp
  cli/learner_program_cli_test.cpp
  cli/doc_figures_test.cpp
  cli/docs_test.cpp
  cli/docs_commands_test.cpp
  cli/maps_cli_test.cpp)
add_dependencies(cli_tests phonglab)
find_package(nlohmann_json REQUIRED)
target_link_libraries(cli_tests PRIVATE nlohmann_json::nlohmann_json phonglab_stb)
if(PHONGLAB_BUILD_LAB)
  target_compile_definitions(cli_tests PRIVATE PHONGLAB_HAVE_LAB)
endif()

if(PHONGLAB_BUILD_LAB)
  phonglab_test(lab_unit_tests unit
    unit/camera_controller_test.cpp
    unit/key_bindings_test.cpp
    unit/lab_controller_test.cpp
    unit/view_gesture_test.cpp)
  target_link_libraries(lab_unit_tests PRIVATE phonglab_app)

  # The lab's GL parts on a headless context: the panel's picture with ImGui's own backend.
  phonglab_test(lab_gl_tests gl gl/panel_cache_test.cpp)
  target_link_libraries(lab_gl_tests PRIVATE phonglab_app)
  target_include_directories(lab_gl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(lab_gl_tests SYSTEM PRIVATE /usr/include/imgui/backends)

  # The lab under Xvfb with real X input (xdotool); `ctest -L e2e` runs these alone.
  phonglab_test(e2e_tests e2e
    e2e/x_session.cpp
    e2e/lab_e2e_test.cpp)
  target_link_libraries(e2e_tests PRIVATE phonglab_cli)
  add_dependencies(e2e_tests phonglab)
endif()

# The sources follow the checked-in .clang-format.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME clang_format_clean
           COMMAND sh -c "git ls-files '*.cpp' '*.h' | xargs ${CLANG_FORMAT} --dry-run --Werror"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(clang_format_clean PROPERTIES LABELS lint)
endif()

# Render state reaches GL through gl/render_state.cpp only: the renderer's draw code, the lab's,
# the page's and the check's name no glEnable, glFrontFace, glDepthFunc or glPolygonOffset of
# their own (they were scattered over draw(), the edges' begin and end, three front-face resets,
# the lab's clear and the panel's copy).
add_test(NAME render_state_in_one_place
         COMMAND sh -c "! grep -nE 'gl(Enable|Disable|FrontFace|CullFace|DepthFunc|DepthMask|PolygonOffset|BlendFunc)\\(|setPolygonLines' src/render/*.cpp src/render/*.h src/app/*.cpp src/app/*.h src/web/*.cpp src/exercise/*.cpp src/exercise/*.h"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(render_state_in_one_place PROPERTIES LABELS lint)

# Every ctest name fits a line of a log: at most 120 characters (gtest's parameter suffixes once
# made them 217). It lists the names ctest sees in this build tree and names any longer one.
add_test(NAME ctest_names_short
         COMMAND sh -c "${CMAKE_CTEST_COMMAND} --test-dir '${CMAKE_BINARY_DIR}' -N | sed -n 's/^ *Test *#[0-9]*: //p' | awk 'length($0) > 120 { print length($0) \": \" $0; bad = 1 } END { if (NR < 100) { print \"only \" NR \" tests listed\"; bad = 1 } exit bad }'")
set_tests_properties(ctest_names_short PROPERTIES LABELS lint)
