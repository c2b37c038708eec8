// GlFeatures: what the current context can do beyond OpenGL ES 3.0 (WebGL2), asked once, so
// that the renderer picks each WebGL2-native equivalent in one place.
#pragma once

namespace phonglab::gl {

struct GlFeatures {
    // Desktop GL: glPolygonMode draws wireframes and edges. Without it (ES, WebGL2) the edges
    // are drawn from barycentric coordinates in the fragment stage.
    bool polygonMode = false;
    // GL_TIME_ELAPSED queries: desktop GL 3.3, or WebGL2's EXT_disjoint_timer_query_webgl2.
    bool timerQueries = false;
    // An OpenGL ES context (WebGL2, or an ES context on the desktop): shaders are GLSL ES 3.00.
    bool es = false;
    // Mesa's llvmpipe: its texture filter's arithmetic is known, and the reference models it
    // (image/texture_sampler.h's SamplerModel).
    bool llvmpipe = false;
};

// Of the current context.
GlFeatures queryFeatures();

// glPolygonMode(GL_FRONT_AND_BACK, GL_LINE or GL_FILL) with the line polygon offset on or off:
// desktop GL only (the names do not exist in WebGL2's headers); call only with polygonMode.
void setPolygonLines(bool lines, bool offset = false);

}  // namespace phonglab::gl
