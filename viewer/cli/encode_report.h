/* "bumpview encode": its figures as a readable table or as JSON, on stdout. */
#ifndef BV_CLI_ENCODE_REPORT_H
#define BV_CLI_ENCODE_REPORT_H

#include "bumpview.h"

#include <stdio.h>

/* One format's result: the figures, and the DDS file written (NULL: none). */
typedef struct bvc_encode_result {
    bv_normal_map_report report;
    const char *output;
} bvc_encode_result;

/* One format: every level, then the totals and timings. */
void bvc_print_encode_table(FILE *out, const char *image, const bvc_encode_result *result);
/* Several formats side by side: level 0 and the whole chain, one line each. */
void bvc_print_formats_table(FILE *out, const char *image, const bvc_encode_result *results, int count);
/* {"image": ..., "width": ..., "source": {...}, "formats": [{...}, ...]} */
bv_result bvc_print_encode_json(FILE *out, const char *image, const bvc_encode_result *results,
                                int count);

#endif
