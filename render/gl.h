#pragma once
// OpenGL 3.3 core entry points. Mesa's libGL (and glvnd's) export every core function, so the prototypes from
// glcorearb.h link directly; no loader is needed. Include this instead of any other GL header.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
