// The floor `phonglab render` is timed against: EGL context, one shader, one triangle, PNG.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <stb_image_write.h>

namespace {

constexpr int kWidth = 800;
constexpr int kHeight = 600;

[[noreturn]] void fail(const char* what) {
    std::fprintf(stderr, "minimal_egl_png: %s\n", what);
    std::exit(1);
}

[[noreturn]] void failEgl(const char* what) {
    std::fprintf(stderr, "minimal_egl_png: %s (EGL error 0x%04X)\n", what,
                 static_cast<unsigned>(eglGetError()));
    std::exit(1);
}

bool hasExtension(const char* list, const char* name) {
    if (list == nullptr) return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    }
    return false;
}

// The display phonglab's HeadlessContext picks: a hardware EGL device first, else Mesa's
// surfaceless platform, else the default display. Same order, so both load the same driver.
EGLDisplay pickDisplay() {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (hasExtension(client, "EGL_EXT_platform_device") &&
        (hasExtension(client, "EGL_EXT_device_enumeration") ||
         hasExtension(client, "EGL_EXT_device_base"))) {
        EGLint count = 0;
        if (eglQueryDevicesEXT(0, nullptr, &count) == EGL_TRUE && count > 0) {
            std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
            eglQueryDevicesEXT(count, devices.data(), &count);
            for (EGLint i = 0; i < count; ++i) {
                const char* ext = eglQueryDeviceStringEXT(devices[i], EGL_EXTENSIONS);
                if (hasExtension(ext, "EGL_MESA_device_software")) continue;
                EGLDisplay d =
                    eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
                if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr) == EGL_TRUE) {
                    return d;
                }
            }
        }
    }
    if (hasExtension(client, "EGL_MESA_platform_surfaceless")) {
        EGLDisplay d =
            eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr) == EGL_TRUE) return d;
    }
    EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (d == EGL_NO_DISPLAY || eglInitialize(d, nullptr, nullptr) != EGL_TRUE) {
        failEgl("no EGL display (no device, surfaceless or default display initialises)");
    }
    return d;
}

// An OpenGL 3.3 core context made current with no surface, as phonglab makes it.
EGLContext makeContext(EGLDisplay display) {
    if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) failEgl("no desktop OpenGL API");
    EGLConfig config = EGL_NO_CONFIG_KHR;
    const bool noConfig =
        hasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_no_config_context");
    if (!noConfig) {
        const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLint count = 0;
        if (eglChooseConfig(display, configAttribs, &config, 1, &count) != EGL_TRUE || count == 0) {
            failEgl("no OpenGL config");
        }
    }
    const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                     3,
                                     EGL_CONTEXT_MINOR_VERSION,
                                     3,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                     EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                     EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
    if (context == EGL_NO_CONTEXT) failEgl("no OpenGL 3.3 core context");
    if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE) {
        failEgl("cannot make the context current without a surface");
    }
    return context;
}

GLuint compile(GLenum type, const char* source) {
    const GLuint shader = glCreateShader(type);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        char log[1024] = {};
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        std::fprintf(stderr, "minimal_egl_png: the shader does not compile:\n%s\n", log);
        std::exit(1);
    }
    return shader;
}

GLuint buildProgram() {
    static const char* const kVertex = R"(#version 330 core
const vec2 corners[3] = vec2[3](vec2(-0.8, -0.8), vec2(0.8, -0.8), vec2(0.0, 0.8));
void main() { gl_Position = vec4(corners[gl_VertexID], 0.0, 1.0); }
)";
    static const char* const kFragment = R"(#version 330 core
out vec4 color;
void main() { color = vec4(1.0, 0.5, 0.2, 1.0); }
)";
    const GLuint vs = compile(GL_VERTEX_SHADER, kVertex);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragment);
    const GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        char log[1024] = {};
        glGetProgramInfoLog(program, sizeof log, nullptr, log);
        std::fprintf(stderr, "minimal_egl_png: the program does not link:\n%s\n", log);
        std::exit(1);
    }
    glDeleteShader(vs);
    glDeleteShader(fs);
    return program;
}

}  // namespace

// scripts/bench-startup.sh times `phonglab render` against this program; it does only the work
// phonglab cannot avoid, the way phonglab does it, so the ratio is phonglab's own cost.
int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: minimal_egl_png OUT.png\n");
        return 2;
    }
    const EGLDisplay display = pickDisplay();
    const EGLContext context = makeContext(display);

    // phonglab's OffscreenTarget: RGBA8 colour and a 24-bit depth renderbuffer, no stencil
    // (a packed depth-stencil buffer makes llvmpipe's clear slower).
    GLuint fbo = 0, renderbuffers[2] = {};
    glGenFramebuffers(1, &fbo);
    glGenRenderbuffers(2, renderbuffers);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, kWidth, kHeight);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              renderbuffers[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, kWidth, kHeight);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                              renderbuffers[1]);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        fail("the 800x600 framebuffer is incomplete");
    }

    const GLuint program = buildProgram();
    // Core profile draws nothing without a vertex array bound, even with no attributes.
    GLuint vao = 0;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);

    glViewport(0, 0, kWidth, kHeight);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glUseProgram(program);
    glDrawArrays(GL_TRIANGLES, 0, 3);

    std::vector<unsigned char> pixels(static_cast<std::size_t>(kWidth) * kHeight * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
        std::fprintf(stderr, "minimal_egl_png: drawing failed with GL error 0x%04X\n",
                     static_cast<unsigned>(e));
        return 1;
    }

    // GL's row 0 is the bottom one. stb's default compression level (8) is what phonglab uses.
    stbi_flip_vertically_on_write(1);
    if (stbi_write_png(argv[1], kWidth, kHeight, 4, pixels.data(), kWidth * 4) == 0) {
        std::fprintf(stderr, "minimal_egl_png: cannot write %s\n", argv[1]);
        return 1;
    }

    // Released as phonglab's HeadlessContext releases them, so both pay for the same teardown.
    glDeleteVertexArrays(1, &vao);
    glDeleteProgram(program);
    glDeleteRenderbuffers(2, renderbuffers);
    glDeleteFramebuffers(1, &fbo);
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display, context);
    eglTerminate(display);
    return 0;
}
