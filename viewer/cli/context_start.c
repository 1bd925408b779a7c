#include "cli.h"

#include <stdio.h>

static void make_context(bvc_context_start *start)
{
    double started = bv_now_ms();
    start->result = bv_context_create(&start->desc, &start->context);
    double made = bv_now_ms();
    start->ms = made - started;
    if (start->result == BV_SUCCESS) {
        start->result = bv_target_create(start->context, &start->target_desc, &start->target);
        start->target_ms = bv_now_ms() - made;
    }
    if (start->result != BV_SUCCESS) {
        snprintf(start->error, sizeof start->error, "%s", bv_last_error());
    }
    bv_context_detach(start->context);
}

static void *context_thread(void *user)
{
    make_context(user);
    return NULL;
}

void bvc_context_start_begin(bvc_context_start *start, const bv_context_desc *desc,
                             const bv_target_desc *target_desc)
{
    *start = (bvc_context_start){.desc = *desc, .target_desc = *target_desc};
    start->threaded = pthread_create(&start->thread, NULL, context_thread, start) == 0;
    if (!start->threaded) {
        make_context(start); /* no thread to be had: the same, only not overlapped */
    }
}

bv_result bvc_context_start_finish(bvc_context_start *start, bv_context **out_context,
                                   bv_target **out_target)
{
    if (start->threaded) {
        pthread_join(start->thread, NULL);
        start->threaded = false;
    }
    if (start->result != BV_SUCCESS) {
        bv_target_destroy(start->target);
        bv_context_destroy(start->context);
        start->target = NULL;
        start->context = NULL;
    }
    *out_context = start->context;
    *out_target = start->target;
    return start->result;
}
