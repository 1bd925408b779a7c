/* Image comparison for the command line: `bumpview diff A B` and `shot --reference`. */
#include "cli.h"

#include <math.h>
#include <stdio.h>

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
