/* `bumpview diff A.png B.png`: two images compared (bvc_compare_with_reference). */
#include "arg_parser.h"
#include "cli.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static const char diff_usage[] =
    "usage: bumpview diff A.png B.png [--diff OUT.png] [--threshold DB]\n";

static const char diff_about[] =
    "bumpview diff: how far two images are apart, in YIQ PSNR (pixelmatch's perceptual colour\n"
    "difference); exit 1 when below the threshold.\n";

typedef struct diff_options {
    const char *files[2];
    int file_count;
    bvc_compare_options compare;
} diff_options;

/* Read at double precision, unlike shot's --threshold (its own message kept too). */
static bool threshold_value(bvc_parser *p, const bvc_option *option, const char *text, void *field)
{
    (void)option;
    char *end = NULL;
    errno = 0;
    double value = strtod(text, &end);
    if (errno || end == text || *end || !(value > 0.0) || !isfinite(value)) {
        return bvc_usage_error(p, "--threshold: '%s' is not a positive number of decibels", text);
    }
    *(double *)field = value;
    return true;
}

static const bvc_option diff_options_table[] = {
    {.name = "--diff", .value = "OUT.png", .parse = bvc_store_string,
     .offset = offsetof(diff_options, compare.diff_output),
     .help = "write a heat-map diff image"},
    {.name = "--threshold", .value = "DB", .parse = threshold_value,
     .offset = offsetof(diff_options, compare.threshold_db),
     .help = "YIQ PSNR below which the images differ (default 40)"},
};

static bool take_image(bvc_parser *p, const char *arg, void *target)
{
    diff_options *out = target;
    if (out->file_count == 2) {
        return bvc_usage_error(p, "diff takes two images, not more (%s)", arg);
    }
    out->files[out->file_count++] = arg;
    return true;
}

/* Its messages stand alone, without the usage, as they always did. */
static int parse_diff(int argc, char **argv, diff_options *out)
{
    const bvc_option_group groups[] = {
        {.title = "options:", .options = diff_options_table,
         .count = BVC_COUNT_OF(diff_options_table), .target = out},
    };
    const bvc_command_line line = {
        .usage = diff_usage, .about = diff_about, .epilog = bvc_exit_codes_text,
        .groups = groups, .group_count = BVC_COUNT_OF(groups),
        .positional = take_image, .positional_target = out,
        .unknown_option = "diff: unknown option or missing value: %s",
        .missing_value = "diff: unknown option or missing value: %s"};
    int code = bvc_parse_arguments(&line, argc, argv, NULL);
    if (code != BVC_PARSED) {
        return code;
    }
    if (out->file_count != 2) {
        fprintf(stderr, "%s", diff_usage);
        return EXIT_USAGE;
    }
    return BVC_PARSED;
}

static int run_diff(int argc, char **argv)
{
    diff_options options = {0};
    int code = parse_diff(argc, argv, &options);
    if (code != BVC_PARSED) {
        return code;
    }
    bv_image a = {0};
    bv_result result = bv_image_read(options.files[0], &a);
    if (result != BV_SUCCESS) {
        fprintf(stderr, "bumpview: error: %s\n", bv_last_error());
        return EXIT_BAD_INPUT;
    }
    options.compare.reference = options.files[1];
    code = bvc_compare_with_reference(&a, options.files[0], &options.compare);
    bv_image_free(&a);
    return code;
}

const bvc_command bvc_diff_command = {
    .name = "diff",
    .summary = "compare two images (YIQ PSNR against a threshold), with a heat-map diff",
    .run = run_diff,
};
