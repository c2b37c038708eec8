# Turns the GLSL files in shaders/ into a C++ source so the binary runs from any working directory.
# phonglab_embed_shaders(OUT <file.cpp> FILES <a.vert> ...): the generated file defines
# phonglab::embeddedShaders(), a table of {name, text}; it is regenerated whenever a shader changes.
function(phonglab_embed_shaders)
  cmake_parse_arguments(ARG "" "OUT" "FILES" ${ARGN})
  add_custom_command(
    OUTPUT ${ARG_OUT}
    COMMAND ${CMAKE_COMMAND} -DOUT=${ARG_OUT} "-DFILES=${ARG_FILES}"
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders_script.cmake
    DEPENDS ${ARG_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders_script.cmake
    COMMENT "Embedding shaders"
    VERBATIM)
endfunction()
