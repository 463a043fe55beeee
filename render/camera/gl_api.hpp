// The OpenGL 3.3+ core API as libOSMesa exports it (prototypes, no loader needed).
// Include this instead of <GL/gl.h> in render/camera/.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
