#include "cli.h"

#include <stdio.h>
#include <time.h>

double bvc_now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e3 + (double)t.tv_nsec * 1e-6;
}

int bvc_exit_code_for(bv_result result)
{
    switch (result) {
    case BV_SUCCESS: return EXIT_OK;
    case BV_ERROR_INVALID_ARGUMENT: return EXIT_USAGE;
    case BV_ERROR_INVALID_FILE:
    case BV_ERROR_UNSUPPORTED: return EXIT_BAD_INPUT;
    case BV_ERROR_IO:
    case BV_ERROR_NO_DISPLAY:
    case BV_ERROR_GL:
    case BV_ERROR_OUT_OF_MEMORY: break;
    }
    return EXIT_SYSTEM;
}

int bvc_fail(bv_result result)
{
    fprintf(stderr, "bumpview: error: %s\n", bv_last_error());
    return bvc_exit_code_for(result);
}
