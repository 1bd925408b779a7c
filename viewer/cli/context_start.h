/* The command's OpenGL context, made on a thread of its own while the main thread loads the
 * scene: creating one loads the driver and LLVM and takes tens of milliseconds that a shot
 * would otherwise wait for. */
#ifndef BV_CONTEXT_START_H
#define BV_CONTEXT_START_H

#include "bumpview.h"

#include <pthread.h>
#include <stdbool.h>

typedef struct bvc_context_start {
    bv_context_desc desc;
    pthread_t thread;
    bool threaded;       /* false: made on the calling thread, in bvc_context_start */
    bv_context *context; /* the rest is the thread's until bvc_context_finish */
    bv_result result;
    double ms;           /* how long the making took */
    char error[1024];    /* bv_last_error() of the thread that made it, on failure */
} bvc_context_start;

/* Starts making a context for `desc`; `start` must stay where it is until finished. */
void bvc_context_start_begin(bvc_context_start *start, const bv_context_desc *desc);
/* Waits for it. On success *out_context is the context, current on no thread (the first call
 * that uses it takes it); on failure start->error says why. */
bv_result bvc_context_start_finish(bvc_context_start *start, bv_context **out_context);

#endif
