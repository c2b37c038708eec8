// The floor the lab's frame is measured against (scripts/bench-panel.sh): a GLFW window of the
// lab's kind (OpenGL 3.3 core, 24-bit depth, no stencil) that only clears and swaps, vsync off,
// printing the median and p95 of its frame times the way `phonglab lab --frames N` does.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <epoxy/gl.h>

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: clear_swap_window WIDTH HEIGHT FRAMES\n");
        return 2;
    }
    const int width = std::atoi(argv[1]), height = std::atoi(argv[2]);
    const int frames = std::atoi(argv[3]);
    if (width <= 0 || height <= 0 || frames <= 0) {
        std::fprintf(stderr, "clear_swap_window: WIDTH, HEIGHT and FRAMES are positive counts\n");
        return 2;
    }
    if (glfwInit() != GLFW_TRUE) {
        std::fprintf(stderr, "clear_swap_window: no display\n");
        return 1;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_STENCIL_BITS, 0);
    GLFWwindow* window = glfwCreateWindow(width, height, "clear_swap_window", nullptr, nullptr);
    if (window == nullptr) {
        std::fprintf(stderr, "clear_swap_window: no OpenGL 3.3 core window\n");
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(0);
    std::vector<double> ms;
    auto last = std::chrono::steady_clock::now();
    for (int i = 0; i <= frames; ++i) {  // the first frame is the warm-up: not counted
        glfwPollEvents();
        glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glfwSwapBuffers(window);
        const auto now = std::chrono::steady_clock::now();
        if (i > 0) ms.push_back(std::chrono::duration<double, std::milli>(now - last).count());
        last = now;
    }
    std::sort(ms.begin(), ms.end());
    std::printf("frames %d median %.3f ms p95 %.3f ms\n", frames, ms[ms.size() / 2],
                ms[std::min(ms.size() - 1, ms.size() * 95 / 100)]);
    glfwDestroyWindow(window);
    glfwTerminate();
    return 0;
}
