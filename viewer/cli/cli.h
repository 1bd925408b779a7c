/* What the bumpview command's parts share: exit codes and error reporting. */
#ifndef BV_CLI_H
#define BV_CLI_H

#include "bumpview.h"

enum exit_code {
    EXIT_OK = 0,
    EXIT_DIFFERENT = 1, /* a comparison found the images further apart than the threshold */
    EXIT_USAGE = 2,
    EXIT_BAD_INPUT = 3,
    EXIT_SYSTEM = 4,
};

/* The exit code for an API result. */
int bvc_exit_code_for(bv_result result);
/* Prints bv_last_error() and returns its exit code. */
int bvc_fail(bv_result result);
/* A monotonic clock in milliseconds, for --timings. */
double bvc_now_ms(void);

#endif
