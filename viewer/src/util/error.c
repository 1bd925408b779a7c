#include "error.h"

#include <stdarg.h>
#include <stdio.h>

/* Per thread, so that threads using separate contexts never read each other's messages. */
static _Thread_local char last_error[1024];

bv_result bvi_fail(bv_result result, const char *format, ...)
{
    va_list args;
    va_start(args, format);
    vsnprintf(last_error, sizeof last_error, format, args);
    va_end(args);
    return result;
}

const char *bv_last_error(void)
{
    return last_error;
}

const char *bv_result_string(bv_result result)
{
    switch (result) {
    case BV_SUCCESS: return "success";
    case BV_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case BV_ERROR_INVALID_FILE: return "invalid file";
    case BV_ERROR_UNSUPPORTED: return "unsupported";
    case BV_ERROR_IO: return "i/o error";
    case BV_ERROR_NO_DISPLAY: return "no display";
    case BV_ERROR_GL: return "opengl error";
    case BV_ERROR_OUT_OF_MEMORY: return "out of memory";
    }
    return "unknown result";
}
