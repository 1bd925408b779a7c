/* Internal: the GL state that a pass of our own between the renderer's draws changes (the MSAA
 * resolve, the normal-map GPU check), saved and put back so that the renderer and the window
 * find theirs as they left it. */
#ifndef BV_GL_STATE_H
#define BV_GL_STATE_H

#include "gl.h"

typedef struct bvi_gl_state {
    GLint framebuffer, program, vertex_array, active_texture, texture, viewport[4];
    GLint pack_alignment;
    GLenum texture_target;
    GLboolean blend, depth, cull, scissor;
} bvi_gl_state;

/* Saves the state, with `texture_target`'s binding on texture unit 0, which is left active. */
bvi_gl_state bvi_gl_state_save(GLenum texture_target);
/* Puts it back; the framebuffer saved is bound for drawing and reading both. */
void bvi_gl_state_restore(const bvi_gl_state *state);
void bvi_gl_set_enabled(GLenum capability, GLboolean enabled);

#endif
