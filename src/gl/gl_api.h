// The GL API phonglab is written against: desktop GL through libepoxy, or WebGL2 (OpenGL ES
// 3.0) under Emscripten. Every GL-using file includes this, never a GL header of its own.
#pragma once

#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#else
#include <epoxy/gl.h>
#endif
