/* Command-line parsing for "bumpview encode". */
#ifndef BV_CLI_ENCODE_OPTIONS_H
#define BV_CLI_ENCODE_OPTIONS_H

#include "bumpview.h"

#include <stdbool.h>
#include <stddef.h>

typedef struct encode_options {
    const char *input;
    bool all_formats;        /* --format all: every storage format side by side */
    bv_normal_format format; /* otherwise */
    const char *output;      /* NULL: measure only */
    bool json;
    int threads;             /* 0: one per core */
    bool no_gpu;             /* no context: no upload, no GPU check, no bc5-driver */
    bv_platform platform;
    bool help;
} encode_options;

/* Parses the arguments after "encode". On a usage error returns false with a message in
 * `error`. */
bool parse_encode_options(int argc, char **argv, encode_options *out, char *error,
                          size_t error_size);

#endif
