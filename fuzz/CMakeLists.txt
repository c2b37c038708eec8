# libFuzzer targets (clang's fuzzer runtime; `make fuzz`): the OBJ reader, the scene file reader,
# the scene flags, the web page's URL query and the shader folder's #include assembly. The whole build is instrumented (see PHONGLAB_FUZZ in the top CMakeLists).
function(phonglab_fuzzer name)
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE ${ARGN} phonglab_warnings)
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
endfunction()

phonglab_fuzzer(obj_reader phonglab_core)
phonglab_fuzzer(scene_file phonglab_core)
phonglab_fuzzer(scene_flags phonglab_cli)
phonglab_fuzzer(scene_query phonglab_core)
phonglab_fuzzer(shader_include phonglab_gl)
