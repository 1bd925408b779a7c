/* Internal: the library's one log. Warnings and info messages go to the caller's bv_log_fn
 * (bv_context_desc, bv_scene_desc, bv_window_desc); without one, warnings go to stderr and info
 * messages nowhere. */
#ifndef BV_LOG_H
#define BV_LOG_H

#include "bumpview.h"

typedef struct bvi_log_sink {
    bv_log_fn fn; /* NULL: warnings to stderr */
    void *user_data;
} bvi_log_sink;

/* `sink` may be NULL: as a sink without a function. Messages are cut at 1023 bytes. */
void bvi_log(const bvi_log_sink *sink, bv_log_level level, const char *format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

#endif
