# Micro-benchmarks of the CPU core (Google Benchmark); GL frame times are `phonglab bench`.
find_package(benchmark REQUIRED)
add_executable(phonglab_microbench core_bench.cpp)
target_link_libraries(phonglab_microbench PRIVATE phonglab_core benchmark::benchmark
                                                  phonglab_warnings)

# The start-up baseline that scripts/bench-startup.sh times `phonglab render` against: its own
# main and only epoxy and stb, so none of phonglab's code or libraries is in its time.
add_executable(minimal_egl_png minimal_egl_png.cpp)
target_link_libraries(minimal_egl_png PRIVATE PkgConfig::EPOXY phonglab_stb phonglab_warnings)

# The chart of scripts/bench-scaling.sh (docs/images/scaling.png).
add_executable(scaling_chart scaling_chart.cpp)
target_link_libraries(scaling_chart PRIVATE phonglab_core phonglab_warnings)

# The web page's frame time in headless Chromium (scripts/bench-web.sh), with the web tests'
# browser driver.
if(PHONGLAB_CHROMIUM)
  add_executable(web_frame_time web_frame_time.cpp ${PROJECT_SOURCE_DIR}/tests/web/chromium.cpp
                                ${PROJECT_SOURCE_DIR}/tests/web/static_server.cpp)
  target_include_directories(web_frame_time PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(web_frame_time PRIVATE phonglab_core phonglab_warnings)
  # The page beside three.js on the same scene (scripts/bench-web-three.sh).
  add_executable(web_vs_three web_vs_three.cpp ${PROJECT_SOURCE_DIR}/tests/web/chromium.cpp
                              ${PROJECT_SOURCE_DIR}/tests/web/static_server.cpp)
  target_include_directories(web_vs_three PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(web_vs_three PRIVATE phonglab_core phonglab_warnings)
endif()

# The lab's frame-time floor for scripts/bench-panel.sh: a window that only clears and swaps.
if(PHONGLAB_BUILD_LAB)
  pkg_check_modules(GLFW_BENCH REQUIRED IMPORTED_TARGET glfw3)
  add_executable(clear_swap_window clear_swap_window.cpp)
  target_link_libraries(clear_swap_window PRIVATE PkgConfig::GLFW_BENCH PkgConfig::EPOXY
                                                  phonglab_warnings)
endif()

# The line-by-line analysis beside a check and the lab's click (bench/line_bench.cpp).
add_executable(phonglab_line_bench line_bench.cpp)
target_link_libraries(phonglab_line_bench PRIVATE phonglab_gl benchmark::benchmark phonglab_warnings)
target_compile_definitions(phonglab_line_bench PRIVATE PHONGLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
