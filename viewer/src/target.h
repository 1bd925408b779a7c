/* Internal: the offscreen render target, multisampled and resolved before read-back. */
#ifndef BV_TARGET_H
#define BV_TARGET_H

#include "context.h"

struct bv_target {
    bv_context *context;
    int width, height, samples;
    GLuint draw_framebuffer;  /* multisampled when samples > 1 */
    GLuint draw_color, draw_depth;
    GLuint resolve_framebuffer; /* single-sampled, read back */
    GLuint resolve_color;
    GLuint timer_query;       /* GL_TIME_ELAPSED around each bv_render's draws */
    double last_frame_ms;     /* its result; negative before the first render */
    bv_render_stats last_stats;
};

/* Resolves the multisampled draw framebuffer into the resolve one, which is left bound for
 * reading. */
void bvi_target_resolve(bv_target *target);
/* Reads the bound read framebuffer (0, 0, width, height) as RGB, top row first; `what` names the
 * read in errors. */
bv_result bvi_read_framebuffer(int width, int height, const char *what, bv_image *out_image);

#endif
