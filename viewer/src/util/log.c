#include "log.h"

#include <stdarg.h>
#include <stdio.h>

void bvi_log(const bvi_log_sink *sink, bv_log_level level, const char *format, ...)
{
    char message[1024];
    va_list args;
    va_start(args, format);
    vsnprintf(message, sizeof message, format, args);
    va_end(args);
    if (sink && sink->fn) {
        sink->fn(level, message, sink->user_data);
    } else if (level == BV_LOG_WARNING) {
        fprintf(stderr, "bumpview: warning: %s\n", message);
    }
}
