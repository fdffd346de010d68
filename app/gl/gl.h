// OpenGL 3.3 core entry points. Mesa's libGL exports every core function, so
// the prototypes from <GL/glext.h> (GL_GLEXT_PROTOTYPES is set by CMake) are
// enough: no loader library.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES
#endif
#include <GL/gl.h>
#include <GL/glext.h>
