/* Internal: the offscreen render target, multisampled and resolved before read-back. */
#ifndef BV_TARGET_H
#define BV_TARGET_H

#include "gpu/context.h"
#include "transmission_pass.h"

#include <stdbool.h>

struct bv_target {
    bv_context *context;
    int width, height, samples;
    GLuint draw_framebuffer;  /* multisampled when samples > 1 */
    GLuint draw_color, draw_depth;
    /* draw_color is a multisample texture that target_resolve.c's shader reads (llvmpipe), not
     * a renderbuffer that glBlitFramebuffer resolves (every other driver). */
    bool resolve_in_shader;
    GLuint resolve_framebuffer; /* single-sampled, read back; 0 when samples is 1 */
    GLuint resolve_color;
    GLuint timer_query;       /* GL_TIME_ELAPSED around each bv_render's draws */
    double last_frame_ms;     /* its result; negative before the first render */
    bool last_transparent;    /* the last render had no background: read back as RGBA */
    bv_render_stats last_stats;
    bvi_transmission_pass transmission; /* made by the first render with a transmissive draw */
};

/* Whether the context's resolve blit is slow enough to resolve in a shader instead: llvmpipe's
 * (target_resolve.c says why). */
bool bvi_resolve_in_shader_pays(const bv_context *context);
/* Resolves the multisampled draw framebuffer into the resolve one, which is left bound for
 * reading (the draw framebuffer itself when there is one sample). The result is the blit's,
 * byte for byte, in either way. */
void bvi_target_resolve(bv_target *target);
/* Reads the bound read framebuffer (0, 0, width, height) as RGB, top row first; `what` names the
 * read in errors (target_read.c). */
bv_result bvi_read_framebuffer(int width, int height, const char *what, bv_image *out_image);
/* Resolves the target and reads it so, its image's memory touched meanwhile where that pays. */
bv_result bvi_target_read(bv_target *target, const char *what, bv_image *out_image);

#endif
