# phonglab's libraries: a GL-free core, the GL renderer, the command line and the lab; or, under
# Emscripten, the web page.

# The sources are listed once; the web page (web/, `make web`) builds the portable ones with
# Emscripten for WebGL2, the desktop build all of them.

# The pure C++ core that builds anywhere: lighting, scene and its schema, geometry, images.
set(PHONGLAB_PORTABLE_CORE
  lighting/shading.cpp
  lighting/light_terms.cpp
  lighting/learner_lights.cpp
  lighting/term_view.cpp
  lighting/map_texels.cpp
  lighting/lobe.cpp
  lighting/normal_matrix.cpp
  lighting/light_animation.cpp
  lighting/gamma.cpp
  scene/scene.cpp
  scene/material_spec.cpp
  scene/material_table.cpp
  scene/lighting_frame.cpp
  scene/overlay_lines.cpp
  scene/value_parsing.cpp
  scene/parameter.cpp
  scene/scene_schema.cpp
  scene/scene_flags.cpp
  scene/demo_scene.cpp
  scene/light_path_view.cpp
  scene/preset.cpp
  scene/scene_json.cpp
  scene/param_axis.cpp
  scene/scene_query.cpp
  scene/normal_matrix_error.cpp
  io/scene_file.cpp
  reference/reference_renderer.cpp
  reference/ray_scene_scan.cpp
  reference/pixel_ledger.cpp
  reference/inspect_arrows.cpp
  reference/side_view.cpp
  reference/reference_check.cpp
  exercise/exercise_table.cpp
  exercise/battery.cpp
  exercise/expected_scene.cpp
  exercise/declared_constants.cpp
  exercise/constant_fit.cpp
  exercise/verdicts.cpp
  exercise/slips.cpp
  exercise/diagnosis.cpp
  exercise/grade.cpp
  exercise/figure_text.cpp
  exercise/report_text.cpp
  exercise/report_json.cpp
  exercise/chapter_quantities.cpp
  exercise/line_finding.cpp
  exercise/line_json.cpp
  geometry/vertex.cpp
  geometry/cube.cpp
  geometry/sphere.cpp
  geometry/mesh_spec.cpp
  geometry/triangle_soup.cpp
  geometry/shapes.cpp
  geometry/occlusion_buffer.cpp
  image/image.cpp
  image/image_compare.cpp
  image/heat_map.cpp
  image/texture_sampler.cpp
  image/builtin_maps.cpp
  image/map_source.cpp
  image/atomic_file.cpp
  image/file_series.cpp
  util/frame_stats.cpp
  util/suggest.cpp
  util/float_text.cpp
  util/utf8.cpp
  util/signal_cleanup.cpp
  util/regular_file.cpp
  util/shell_word.cpp)
# GL through gl/gl_api.h: desktop GL or WebGL2.
set(PHONGLAB_PORTABLE_GL
  gl/gl_object.cpp
  gl/gl_error.cpp
  gl/gl_features.cpp
  gl/render_state.cpp
  gl/shader_program.cpp
  gl/gpu_timer.cpp
  render/shader_library.cpp
  render/offscreen_target.cpp
  render/map_texture.cpp
  render/uniform_blocks.cpp
  render/pipeline_key.cpp
  render/program_cache.cpp
  render/gpu_mesh.cpp
  render/frame_plan.cpp
  render/shader_constants.cpp
  render/scene_renderer.cpp
  render/scene_programs.cpp
  render/object_pass.cpp
  render/light_cube_pass.cpp
  render/line_pass.cpp
  render/learner_program.cpp
  render/learner_trace.cpp
  exercise/battery_images.cpp
  exercise/line_analysis.cpp
  exercise/starters.cpp
  lab/camera_controller.cpp
  lab/key_bindings.cpp
  lab/lab_controller.cpp
  lab/lab_notes.cpp
  lab/map_check.cpp
  lab/panel_sections.cpp
  lab/view_gesture.cpp
  lab/view_pointer.cpp
  render/render_image.cpp
  render/image_blitter.cpp
  render/gpu_ledger.cpp)

set(PHONGLAB_SHADERS
  ${PROJECT_SOURCE_DIR}/shaders/light_types.glsl
  ${PROJECT_SOURCE_DIR}/shaders/lighting.glsl
  ${PROJECT_SOURCE_DIR}/shaders/blocks.glsl
  ${PROJECT_SOURCE_DIR}/shaders/light_sums.glsl
  ${PROJECT_SOURCE_DIR}/shaders/custom_light.glsl
  ${PROJECT_SOURCE_DIR}/shaders/instance.glsl
  ${PROJECT_SOURCE_DIR}/shaders/edges.glsl
  ${PROJECT_SOURCE_DIR}/shaders/output.glsl
  ${PROJECT_SOURCE_DIR}/shaders/maps.glsl
  ${PROJECT_SOURCE_DIR}/shaders/object.vert
  ${PROJECT_SOURCE_DIR}/shaders/object.frag
  ${PROJECT_SOURCE_DIR}/shaders/light_cube.vert
  ${PROJECT_SOURCE_DIR}/shaders/light_cube.frag
  ${PROJECT_SOURCE_DIR}/shaders/lines.vert
  ${PROJECT_SOURCE_DIR}/shaders/lines.frag)
set(PHONGLAB_EMBEDDED ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
phonglab_embed_shaders(OUT ${PHONGLAB_EMBEDDED} FILES ${PHONGLAB_SHADERS})
# The exercises' starter files (`phonglab exercise start`), kept beside the shaders in the binary:
# every file of exercises/, so that an exercise's starters are its row's names and the files.
file(GLOB PHONGLAB_STARTERS CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/exercises/*.vert ${PROJECT_SOURCE_DIR}/exercises/*.frag)
list(SORT PHONGLAB_STARTERS)
set(PHONGLAB_EMBEDDED_STARTERS ${CMAKE_CURRENT_BINARY_DIR}/embedded_starters.cpp)
phonglab_embed_shaders(OUT ${PHONGLAB_EMBEDDED_STARTERS} FILES ${PHONGLAB_STARTERS}
                       FUNCTION embeddedStarters)

if(EMSCRIPTEN)
  include(${PROJECT_SOURCE_DIR}/cmake/Web.cmake)
  return()
endif()

# The desktop core: the above, the CPU reference (Embree), OBJ files, PNGs, fonts, sheets.
add_library(phonglab_core STATIC
  ${PHONGLAB_PORTABLE_CORE}
  reference/ray_scene_embree.cpp
  io/obj_reader.cpp
  io/mesh_library.cpp
  lab/mesh_check.cpp
  image/png_io.cpp
  image/texture_file.cpp
  image/draw.cpp
  image/lobe_plot.cpp
  image/text.cpp
  image/font.cpp
  image/contact_sheet.cpp
  image/line_plot.cpp)
target_include_directories(phonglab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
phonglab_precompile(phonglab_core)
# The labels' face (image/font.h): Debian's fonts-dejavu-core, found now, read at run time.
find_file(PHONGLAB_FONT_FILE DejaVuSans.ttf PATHS /usr/share/fonts/truetype/dejavu
          DOC "the TrueType font of the labels phonglab writes on images" REQUIRED)
set_source_files_properties(image/font.cpp PROPERTIES
  COMPILE_DEFINITIONS "PHONGLAB_FONT_FILE=\"${PHONGLAB_FONT_FILE}\"")
find_package(nlohmann_json REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(embree 3 REQUIRED)
# The reference's ray queries by Embree (reference/ray_scene.h); the web build has the scan only.
target_compile_definitions(phonglab_core PUBLIC PHONGLAB_HAVE_EMBREE)
target_link_libraries(phonglab_core PUBLIC phonglab_glm nlohmann_json::nlohmann_json
                                    PRIVATE phonglab_stb phonglab_warnings tinyobjloader::tinyobjloader)
if(PHONGLAB_SANITIZE OR PHONGLAB_FUZZ)
  # Linked as usual: start-up time does not matter there, and LeakSanitizer's exit-time scan
  # crashed once on the threads of a dlopen'ed Embree (TBB's workers).
  target_link_libraries(phonglab_core PRIVATE embree)
else()
  # Embree's headers only: reference/embree_loader.cpp opens the library when a ray is first
  # cast, which `render` never does (docs/PERFORMANCE.md, start-up).
  get_target_property(PHONGLAB_EMBREE_INCLUDES embree INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(phonglab_core SYSTEM PRIVATE ${PHONGLAB_EMBREE_INCLUDES})
  target_sources(phonglab_core PRIVATE reference/embree_loader.cpp)
  target_link_libraries(phonglab_core PUBLIC ${CMAKE_DL_LIBS})
endif()

# The learner's GLSL as a tree: Khronos glslang's front end (Debian's glslang-dev, static).
# Its package config links Threads::Threads without finding it.
find_package(Threads REQUIRED)
find_package(glslang REQUIRED CONFIG)
add_library(phonglab_glsl STATIC glsl/glsl_tree.cpp glsl/glsl_printer.cpp)
target_include_directories(phonglab_glsl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phonglab_glsl PRIVATE glslang::glslang glslang::glslang-default-resource-limits
                                    phonglab_warnings)
if(PHONGLAB_SANITIZE OR PHONGLAB_FUZZ)
  # Debian builds glslang without RTTI: UBSan's vptr check would need its classes' typeinfo.
  target_compile_options(phonglab_glsl PRIVATE -fno-sanitize=vptr)
endif()

# GL: RAII wrappers, the headless EGL platform, and the scene renderer.
add_library(phonglab_gl STATIC
  ${PHONGLAB_PORTABLE_GL}
  platform/headless_context.cpp
  platform/file_watcher.cpp
  render/tessellation_sweep.cpp
  exercise/exercise_runner.cpp
  ${PHONGLAB_EMBEDDED}
  ${PHONGLAB_EMBEDDED_STARTERS})
target_link_libraries(phonglab_gl PUBLIC phonglab_core phonglab_glsl PkgConfig::EPOXY PkgConfig::EGL ${CMAKE_DL_LIBS}
                                  PRIVATE phonglab_warnings)
phonglab_precompile_like(phonglab_gl phonglab_core)

# The command line: flag parsing is a library so the tests can call it without a process.
add_library(phonglab_cli STATIC
  cli/scene_flags.cpp
  cli/output_file.cpp
  cli/pixel_option.cpp
  cli/render_command.cpp
  cli/compare_command.cpp
  cli/explain_command.cpp
  cli/check_command.cpp
  cli/exercise_command.cpp
  cli/bench_command.cpp
  cli/tessellation_command.cpp
  cli/progress_bar.cpp
  cli/ffmpeg_pipe.cpp
  cli/sweep_command.cpp
  cli/animate_command.cpp
  cli/shaders_command.cpp
  cli/flag_reference.cpp)
target_link_libraries(phonglab_cli PUBLIC phonglab_gl CLI11::CLI11 PRIVATE phonglab_warnings)
phonglab_precompile_like(phonglab_cli phonglab_core)

add_executable(phonglab cli/main.cpp)
target_link_libraries(phonglab PRIVATE phonglab_cli phonglab_warnings)
target_compile_definitions(phonglab PRIVATE PHONGLAB_VERSION="${PROJECT_VERSION}")

if(PHONGLAB_BUILD_LAB)
  add_subdirectory(app)
endif()
