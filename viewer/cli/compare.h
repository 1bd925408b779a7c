/* Image comparison for the command line: `bumpview diff A B` and `shot --reference`. */
#ifndef BV_CLI_COMPARE_H
#define BV_CLI_COMPARE_H

#include "bumpview.h"

typedef struct bvc_compare_options {
    const char *reference;   /* NULL: no comparison */
    const char *diff_output; /* NULL: no diff image */
    double threshold_db;     /* 0: BV_COMPARE_DEFAULT_THRESHOLD_DB */
} bvc_compare_options;

/* Compares `image` (named `name` in messages) with the reference file; prints the metric and
 * the verdict on stdout; writes the diff image when asked. Returns the exit code: 0 within the
 * threshold, 1 beyond it, 3 when the reference cannot be read or differs in size. */
int bvc_compare_with_reference(const bv_image *image, const char *name,
                               const bvc_compare_options *options);
/* `bumpview diff A.png B.png [--diff OUT.png] [--threshold DB]`. */
int bvc_run_diff(int argc, char **argv);

#endif
