# The lab: GLFW window, Dear ImGui panel (Debian's static libimgui with its GLFW/OpenGL3 backends).
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_library(phonglab_app STATIC
  panel_cache.cpp
  widget_layout.cpp
  lab_panel.cpp
  panel_widgets.cpp
  inspect_panel.cpp
  exercise_panel.cpp
  lab_app.cpp
  ../platform/lab_window.cpp)
# The lab edits a Scene and draws it; it knows nothing of the command line.
target_link_libraries(phonglab_app PUBLIC phonglab_gl PkgConfig::GLFW PkgConfig::IMGUI
                                   PRIVATE phonglab_warnings ${CMAKE_DL_LIBS})
target_include_directories(phonglab_app SYSTEM PRIVATE /usr/include/imgui/backends)
phonglab_precompile(phonglab_app <imgui.h>)

target_sources(phonglab PRIVATE ../cli/lab_command.cpp)
target_link_libraries(phonglab PRIVATE phonglab_app)
target_compile_definitions(phonglab PRIVATE PHONGLAB_HAVE_LAB)
