#include "gl_state.h"

void bvi_gl_set_enabled(GLenum capability, GLboolean enabled)
{
    if (enabled) {
        glEnable(capability);
    } else {
        glDisable(capability);
    }
}

bvi_gl_state bvi_gl_state_save(GLenum texture_target)
{
    bvi_gl_state s = {.texture_target = texture_target};
    GLenum binding = texture_target == GL_TEXTURE_2D_MULTISAMPLE ? GL_TEXTURE_BINDING_2D_MULTISAMPLE
                                                                 : GL_TEXTURE_BINDING_2D;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &s.framebuffer);
    glGetIntegerv(GL_CURRENT_PROGRAM, &s.program);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &s.vertex_array);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &s.active_texture);
    glActiveTexture(GL_TEXTURE0);
    glGetIntegerv(binding, &s.texture);
    glGetIntegerv(GL_VIEWPORT, s.viewport);
    glGetIntegerv(GL_PACK_ALIGNMENT, &s.pack_alignment);
    s.blend = glIsEnabled(GL_BLEND);
    s.depth = glIsEnabled(GL_DEPTH_TEST);
    s.cull = glIsEnabled(GL_CULL_FACE);
    s.scissor = glIsEnabled(GL_SCISSOR_TEST);
    return s;
}

void bvi_gl_state_restore(const bvi_gl_state *s)
{
    glBindFramebuffer(GL_FRAMEBUFFER, (GLuint)s->framebuffer);
    glUseProgram((GLuint)s->program);
    glBindVertexArray((GLuint)s->vertex_array);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(s->texture_target, (GLuint)s->texture);
    glActiveTexture((GLenum)s->active_texture);
    glViewport(s->viewport[0], s->viewport[1], s->viewport[2], s->viewport[3]);
    glPixelStorei(GL_PACK_ALIGNMENT, s->pack_alignment);
    bvi_gl_set_enabled(GL_BLEND, s->blend);
    bvi_gl_set_enabled(GL_DEPTH_TEST, s->depth);
    bvi_gl_set_enabled(GL_CULL_FACE, s->cull);
    bvi_gl_set_enabled(GL_SCISSOR_TEST, s->scissor);
}
