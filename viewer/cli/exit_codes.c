#include "exit_codes.h"

#include <stdio.h>

int exit_code_for(bv_result result)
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

int fail(bv_result result)
{
    fprintf(stderr, "bumpview: error: %s\n", bv_last_error());
    return exit_code_for(result);
}
