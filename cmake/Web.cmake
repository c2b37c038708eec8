# The web page: src/web/ (the lab, its panel's, inspect tool's and exercise's calls) with the
# portable core and renderer, compiled by Emscripten for WebGL2 into build/web/ (phonglab.js, phonglab.wasm) beside the page's own files (web/).
set(PHONGLAB_WEB_OUT ${PROJECT_SOURCE_DIR}/build/web CACHE PATH "where `make web` puts the page")

# Khronos glslang built by Emscripten (scripts/glslang-wasm.sh, which `make web` runs first): the
# learner's GLSL read as the desktop reads it (src/glsl), printed as GLSL ES for WebGL2.
set(PHONGLAB_WASM_GLSLANG "$ENV{HOME}/.cache/phonglab/glslang-12.0.0-wasm/install"
    CACHE PATH "glslang built for the page (scripts/glslang-wasm.sh prints its folder)")
if(NOT EXISTS ${PHONGLAB_WASM_GLSLANG}/lib/libMachineIndependent.a)
  message(FATAL_ERROR "no glslang for the page in ${PHONGLAB_WASM_GLSLANG}: run "
                      "scripts/glslang-wasm.sh (make web does) and give its folder's install/ as "
                      "-DPHONGLAB_WASM_GLSLANG")
endif()
add_library(phonglab_web_glslang INTERFACE)
target_include_directories(phonglab_web_glslang SYSTEM INTERFACE ${PHONGLAB_WASM_GLSLANG}/include)
target_link_libraries(phonglab_web_glslang INTERFACE
  ${PHONGLAB_WASM_GLSLANG}/lib/libglslang.a
  ${PHONGLAB_WASM_GLSLANG}/lib/libMachineIndependent.a
  ${PHONGLAB_WASM_GLSLANG}/lib/libOSDependent.a
  ${PHONGLAB_WASM_GLSLANG}/lib/libGenericCodeGen.a
  ${PHONGLAB_WASM_GLSLANG}/lib/libOGLCompiler.a)
# glslang's own default limits, compiled as its authors wrote it (their warnings are theirs).
set(PHONGLAB_WASM_GLSLANG_LIMITS ${PHONGLAB_WASM_GLSLANG}/src/ResourceLimits.cpp)
set_source_files_properties(${PHONGLAB_WASM_GLSLANG_LIMITS} PROPERTIES COMPILE_OPTIONS "-w")

add_executable(phonglab_web
  glsl/glsl_tree.cpp
  glsl/glsl_printer.cpp
  ${PHONGLAB_WASM_GLSLANG_LIMITS}
  web/web_lab.cpp
  web/web_panel.cpp
  web/web_inspect.cpp
  web/web_exercise.cpp
  util/allocation_counter.cpp
  ${PHONGLAB_PORTABLE_CORE}
  ${PHONGLAB_PORTABLE_GL}
  ${PHONGLAB_EMBEDDED}
  ${PHONGLAB_EMBEDDED_STARTERS})
target_include_directories(phonglab_web PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phonglab_web PRIVATE phonglab_glm phonglab_web_glslang phonglab_warnings)
# Exceptions carry every usage error (a bad URL parameter's message): they must be caught.
target_compile_options(phonglab_web PRIVATE -fexceptions)
set(PHONGLAB_WEB_EXPORTS
  _pl_init _pl_frame_status _pl_allocations _pl_fatal _pl_errors _pl_page _pl_schema _pl_values _pl_set _pl_command _pl_query _pl_scene_json
  _pl_load_scene _pl_key _pl_keys _pl_held _pl_frame _pl_split _pl_split_difference _pl_demo _pl_sections _pl_pick _pl_pointer _pl_inspect _pl_arrows _pl_status _pl_read_pixels _pl_sync
  _pl_program _pl_exercises _pl_starter _pl_check _pl_lines _pl_map _malloc _free)
string(REPLACE ";" "," PHONGLAB_WEB_EXPORTS_TEXT "${PHONGLAB_WEB_EXPORTS}")
target_link_options(phonglab_web PRIVATE
  -fexceptions
  -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1
  -sMODULARIZE=1 -sEXPORT_NAME=createPhonglab
  -sENVIRONMENT=web
  -sEXPORTED_FUNCTIONS=${PHONGLAB_WEB_EXPORTS_TEXT}
  "-sEXPORTED_RUNTIME_METHODS=ccall,cwrap,UTF8ToString,HEAPU8,HEAPF64")
set_target_properties(phonglab_web PROPERTIES OUTPUT_NAME phonglab SUFFIX ".js"
                                              RUNTIME_OUTPUT_DIRECTORY ${PHONGLAB_WEB_OUT})

# The page's own files, copied beside the program whenever they change.
set(PHONGLAB_WEB_PAGE index.html lab.js lab.css)
set(PHONGLAB_WEB_PAGE_SOURCES)
foreach(f ${PHONGLAB_WEB_PAGE})
  list(APPEND PHONGLAB_WEB_PAGE_SOURCES ${PROJECT_SOURCE_DIR}/web/${f})
endforeach()
foreach(f ${PHONGLAB_WEB_PAGE})
  configure_file(${PROJECT_SOURCE_DIR}/web/${f} ${PHONGLAB_WEB_OUT}/${f} COPYONLY)
endforeach()
# The service worker, stamped with a hash of the files it caches once they are built.
set(PHONGLAB_WEB_CACHED ${PHONGLAB_WEB_PAGE} phonglab.js phonglab.wasm)
string(REPLACE ";" "," PHONGLAB_WEB_CACHED_TEXT "${PHONGLAB_WEB_CACHED}")
add_custom_command(
  OUTPUT ${PHONGLAB_WEB_OUT}/sw.js
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR}/web/sw.js -DOUT_DIR=${PHONGLAB_WEB_OUT}
          -DFILES=${PHONGLAB_WEB_CACHED_TEXT} -P ${PROJECT_SOURCE_DIR}/cmake/StampServiceWorker.cmake
  DEPENDS phonglab_web ${PROJECT_SOURCE_DIR}/web/sw.js ${PROJECT_SOURCE_DIR}/cmake/StampServiceWorker.cmake
          ${PHONGLAB_WEB_PAGE_SOURCES}
  COMMENT "stamping the service worker with the build's hash" VERBATIM)
add_custom_target(phonglab_web_worker ALL DEPENDS ${PHONGLAB_WEB_OUT}/sw.js)
