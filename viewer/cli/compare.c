#include "compare.h"

#include "cli.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static double threshold_of(const bvc_compare_options *options)
{
    return options->threshold_db > 0.0 ? options->threshold_db : BV_COMPARE_DEFAULT_THRESHOLD_DB;
}

static void print_report(const char *a, const char *b, const bv_compare_report *r, double threshold,
                         bool same)
{
    char psnr[32];
    if (isinf(r->psnr_db)) {
        snprintf(psnr, sizeof psnr, "inf (identical)");
    } else {
        snprintf(psnr, sizeof psnr, "%.2f dB", r->psnr_db);
    }
    printf("%s vs %s: YIQ PSNR %s, threshold %.2f dB: %s; %llu of %llu pixels differ "
           "(%.3f%%), largest difference %.3f\n",
           a, b, psnr, threshold, same ? "same" : "DIFFERENT",
           (unsigned long long)r->differing_pixels, (unsigned long long)r->pixels,
           r->pixels ? 100.0 * (double)r->differing_pixels / (double)r->pixels : 0.0, r->max_difference);
}

/* Size mismatches and unreadable files are bad input (3), whatever the API calls them. */
static int compare_images(const bv_image *a, const char *name_a, const bv_image *b,
                          const char *name_b, const bvc_compare_options *options)
{
    bv_compare_report report;
    bv_image diff = {0};
    bv_result result = bv_image_compare(a, b, &report, options->diff_output ? &diff : NULL);
    if (result != BV_SUCCESS) {
        fprintf(stderr, "bumpview: error: %s and %s: %s\n", name_a, name_b, bv_last_error());
        return EXIT_BAD_INPUT;
    }
    double threshold = threshold_of(options);
    bool same = report.psnr_db >= threshold;
    print_report(name_a, name_b, &report, threshold, same);
    if (options->diff_output) {
        result = bv_image_write(&diff, options->diff_output);
        bv_image_free(&diff);
        if (result != BV_SUCCESS) {
            return bvc_fail(result);
        }
    }
    return same ? EXIT_OK : EXIT_DIFFERENT;
}

int bvc_compare_with_reference(const bv_image *image, const char *name,
                               const bvc_compare_options *options)
{
    bv_image reference = {0};
    bv_result result = bv_image_read(options->reference, &reference);
    if (result != BV_SUCCESS) {
        fprintf(stderr, "bumpview: error: reference %s\n", bv_last_error());
        return EXIT_BAD_INPUT;
    }
    int code = compare_images(image, name, &reference, options->reference, options);
    bv_image_free(&reference);
    return code;
}

static bool parse_threshold(const char *text, double *out)
{
    char *end = NULL;
    errno = 0;
    double value = strtod(text, &end);
    if (errno || end == text || *end || !(value > 0.0) || !isfinite(value)) {
        fprintf(stderr, "bumpview: --threshold: '%s' is not a positive number of decibels\n", text);
        return false;
    }
    *out = value;
    return true;
}

int bvc_run_diff(int argc, char **argv)
{
    const char *files[2] = {NULL, NULL};
    int file_count = 0;
    bvc_compare_options options = {0};
    for (int i = 0; i < argc; i++) {
        const char *arg = argv[i];
        bool has_value = i + 1 < argc;
        if (strcmp(arg, "--diff") == 0 && has_value) {
            options.diff_output = argv[++i];
        } else if (strcmp(arg, "--threshold") == 0 && has_value) {
            if (!parse_threshold(argv[++i], &options.threshold_db)) {
                return EXIT_USAGE;
            }
        } else if (arg[0] == '-' && arg[1] != '\0') {
            fprintf(stderr, "bumpview: diff: unknown option or missing value: %s\n", arg);
            return EXIT_USAGE;
        } else if (file_count < 2) {
            files[file_count++] = arg;
        } else {
            fprintf(stderr, "bumpview: diff takes two images, not more (%s)\n", arg);
            return EXIT_USAGE;
        }
    }
    if (file_count != 2) {
        fprintf(stderr, "usage: bumpview diff A.png B.png [--diff OUT.png] [--threshold DB]\n");
        return EXIT_USAGE;
    }
    bv_image a = {0};
    bv_result result = bv_image_read(files[0], &a);
    if (result != BV_SUCCESS) {
        fprintf(stderr, "bumpview: error: %s\n", bv_last_error());
        return EXIT_BAD_INPUT;
    }
    options.reference = files[1];
    int code = bvc_compare_with_reference(&a, files[0], &options);
    bv_image_free(&a);
    return code;
}
