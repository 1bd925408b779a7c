/* Comparing two renders as a person would: the perceptual colour difference of Kotsarenko and
 * Ramos ("Measuring perceived color difference using YIQ NTSC transmission color space in
 * mobile applications", 2010), the metric of pixelmatch and of many screenshot-testing tools,
 * summarised as a peak signal-to-noise ratio in decibels, with a heat-map diff image. */
#include "bumpview.h"

#include "util/error.h"
#include "util/large_alloc.h"

#include <math.h>
#include <string.h>

/* The largest difference of two 8-bit colours in this metric (black against white). */
#define YIQ_MAX_DELTA 35215.0
/* pixelmatch's default threshold, 0.1, squared: a pixel differs above 1% of the largest delta. */
#define DIFFERING_SHARE 0.01

/* A pixel's RGB, alpha-blended onto white as pixelmatch does, so transparency counts. */
static void pixel_rgb(const bv_image *image, size_t i, double rgb[3])
{
    const uint8_t *p = &image->pixels[i * (size_t)image->channels];
    if (image->channels < 3) {
        double grey = p[0];
        double alpha = image->channels == 2 ? p[1] / 255.0 : 1.0;
        rgb[0] = rgb[1] = rgb[2] = 255.0 + (grey - 255.0) * alpha;
        return;
    }
    double alpha = image->channels == 4 ? p[3] / 255.0 : 1.0;
    for (int c = 0; c < 3; c++) {
        rgb[c] = 255.0 + (p[c] - 255.0) * alpha;
    }
}

/* The squared YIQ difference, weighted as the paper's fitted formula: 0.5053 dY^2 + 0.299 dI^2
 * + 0.1957 dQ^2. */
static double yiq_delta(const double a[3], const double b[3])
{
    double dr = a[0] - b[0], dg = a[1] - b[1], db = a[2] - b[2];
    double y = dr * 0.29889531 + dg * 0.58662247 + db * 0.11448223;
    double i = dr * 0.59597799 - dg * 0.27417610 - db * 0.32180189;
    double q = dr * 0.21147017 - dg * 0.52261711 + db * 0.31114694;
    return 0.5053 * y * y + 0.299 * i * i + 0.1957 * q * q;
}

/* The diff image: the first image faded to a light grey where the two agree, and a heat ramp
 * from red (just over the threshold) through yellow to white (half the largest difference and
 * more) where they do not, so that differences stand out at a glance. */
static void diff_pixel(const double a[3], double delta, uint8_t out[3])
{
    if (delta <= DIFFERING_SHARE * YIQ_MAX_DELTA) {
        double grey = 0.299 * a[0] + 0.587 * a[1] + 0.114 * a[2];
        uint8_t faded = (uint8_t)(255.0 - 0.1 * (255.0 - grey) + 0.5);
        out[0] = out[1] = out[2] = faded;
        return;
    }
    double level = sqrt(delta / YIQ_MAX_DELTA); /* over 0.1 here */
    double x = 0.34 + 0.66 * fmin(1.0, (level - 0.1) / 0.4);
    out[0] = (uint8_t)(255.0 * fmin(1.0, 3.0 * x) + 0.5);
    out[1] = (uint8_t)(255.0 * fmin(1.0, fmax(0.0, 3.0 * x - 1.0)) + 0.5);
    out[2] = (uint8_t)(255.0 * fmin(1.0, fmax(0.0, 3.0 * x - 2.0)) + 0.5);
}

bv_result bv_image_compare(const bv_image *a, const bv_image *b, bv_compare_report *out_report,
                           bv_image *out_diff)
{
    if (!a || !b || !out_report || !a->pixels || !b->pixels) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_image_compare: NULL argument");
    }
    if (a->width != b->width || a->height != b->height) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "the images differ in size: %dx%d against %dx%d",
                        a->width, a->height, b->width, b->height);
    }
    if (a->channels < 1 || a->channels > 4 || b->channels < 1 || b->channels > 4) {
        return bvi_fail(BV_ERROR_UNSUPPORTED, "images of %d and %d channels", a->channels, b->channels);
    }
    size_t count = (size_t)a->width * (size_t)a->height;
    uint8_t *diff = NULL;
    if (out_diff) {
        diff = bvi_large_alloc(count * 3);
        if (!diff) {
            return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "diff image: out of memory");
        }
    }
    const double differing = DIFFERING_SHARE * YIQ_MAX_DELTA;
    double sum = 0.0, max = 0.0;
    uint64_t differing_pixels = 0;
    for (size_t i = 0; i < count; i++) {
        double pa[3], pb[3];
        pixel_rgb(a, i, pa);
        pixel_rgb(b, i, pb);
        double delta = yiq_delta(pa, pb);
        sum += delta;
        max = delta > max ? delta : max;
        differing_pixels += delta > differing;
        if (diff) {
            diff_pixel(pa, delta, &diff[3 * i]);
        }
    }
    double mean = count ? sum / (double)count : 0.0;
    *out_report = (bv_compare_report){
        .psnr_db = mean > 0.0 ? 10.0 * log10(YIQ_MAX_DELTA / mean) : INFINITY,
        .max_difference = sqrt(max / YIQ_MAX_DELTA),
        .differing_pixels = differing_pixels,
        .pixels = (uint64_t)count,
    };
    if (out_diff) {
        *out_diff = (bv_image){a->width, a->height, 3, diff};
    }
    return BV_SUCCESS;
}
