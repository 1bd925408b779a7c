/* The command's OpenGL context and render target, made on a thread of its own while the main
 * thread loads the scene: creating a context loads the driver and LLVM, and a target allocates
 * its multisampled buffers, tens of milliseconds that a shot would otherwise wait for. */
#ifndef BV_CONTEXT_START_H
#define BV_CONTEXT_START_H

#include "bumpview.h"

#include <pthread.h>
#include <stdbool.h>

typedef struct bvc_context_start {
    bv_context_desc desc;
    bv_target_desc target_desc;
    pthread_t thread;
    bool threaded;       /* false: made on the calling thread, in bvc_context_start_begin */
    bv_context *context; /* the rest is the thread's until bvc_context_start_finish */
    bv_target *target;
    bv_result result;
    double ms, target_ms; /* how long the making of each took */
    char error[1024];    /* bv_last_error() of the thread that made it, on failure */
} bvc_context_start;

/* Starts making a context for `desc` and a target for `target_desc` in it; `start` must stay
 * where it is until finished. */
void bvc_context_start_begin(bvc_context_start *start, const bv_context_desc *desc,
                             const bv_target_desc *target_desc);
/* Waits for them. On success *out_context is the context, current on no thread (the first call
 * that uses it takes it), and *out_target the target; on failure start->error says why, and
 * whatever was made is destroyed. */
bv_result bvc_context_start_finish(bvc_context_start *start, bv_context **out_context,
                                   bv_target **out_target);

#endif
