/* The bumpview command's exit codes, shared by its commands. */
#ifndef BV_CLI_EXIT_CODES_H
#define BV_CLI_EXIT_CODES_H

#include "bumpview.h"

enum exit_code {
    EXIT_OK = 0,
    EXIT_USAGE = 2,
    EXIT_BAD_INPUT = 3,
    EXIT_SYSTEM = 4,
};

/* The exit code for a failed call of the API. */
int exit_code_for(bv_result result);
/* Prints bv_last_error() as the command's error and returns exit_code_for(result). */
int fail(bv_result result);

#endif
