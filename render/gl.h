// The one place render/ includes OpenGL: core-profile prototypes from <GL/glcorearb.h>, resolved
// by glvnd's libOpenGL against whichever context is current (GLX window or EGL surfaceless).
// Public render/ headers do not include this, so the app may use its own GL loader alongside.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
