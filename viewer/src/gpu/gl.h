/* Internal: OpenGL core profile declarations. GLVND's libOpenGL exports every core entry point,
 * so functions are linked directly; the context's version (checked at creation) decides which
 * may be called. */
#ifndef BV_GL_H
#define BV_GL_H

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#endif
