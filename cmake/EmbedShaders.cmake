# Turns the GLSL files in shaders/ into a C++ source so the binary runs from any working directory.
# phonglab_embed_shaders(OUT <file.cpp> FILES <a.vert> ... [FUNCTION name]): the generated file
# defines phonglab::embeddedShaders() (or FUNCTION()), a table of {name, text}; it is
# regenerated whenever a file changes.
function(phonglab_embed_shaders)
  cmake_parse_arguments(ARG "" "OUT;FUNCTION" "FILES" ${ARGN})
  if(NOT ARG_FUNCTION)
    set(ARG_FUNCTION embeddedShaders)
  endif()
  add_custom_command(
    OUTPUT ${ARG_OUT}
    COMMAND ${CMAKE_COMMAND} -DOUT=${ARG_OUT} "-DFILES=${ARG_FILES}" -DFUNCTION=${ARG_FUNCTION}
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders_script.cmake
    DEPENDS ${ARG_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders_script.cmake
    COMMENT "Embedding shaders"
    VERBATIM)
endfunction()
