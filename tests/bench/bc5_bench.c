/* Benchmark of our BC5 encoder (not a pass/fail test) on normal maps, beside libsquish, stb_dxt,
 * the min/max-endpoint baseline and, on 256x256 crops only, the exhaustive optimum.
 *
 * For each image: on the whole image, each encoder's per-channel PSNR, the mean angular error of
 * the decoded normal and megapixels per second, the median of RUNS runs taken in turns (run r of
 * every encoder, then run r + 1), so that a change of load touches them alike: ours on the fastest
 * path (AVX2 where the processor has it) on 1 and 2 threads and on the baseline path (SSE2) on
 * one, the others on one. Each one-thread run is timed twice: by the wall clock and by the CPU
 * time of the thread (what one core spent on it, less sensitive to other processes on a loaded
 * machine). Then the same quality figures on the image's most detailed 256x256 tile (of those on
 * a 256-pixel grid, the one whose 4x4 blocks have the largest sum of red and green ranges), where
 * the exhaustive optimum is affordable, with each encoder's gap to it; and a summary of ours
 * against stb_dxt.
 *
 * Every encoder's blocks are decoded by bvi_bc5_decode_image (palette entries as exact
 * fractions, Khronos Data Format Specification, BC4 unsigned). The normal of a texel is
 * (2r - 1, 2g - 1, sqrt(max(0, 1 - x^2 - y^2))), normalised, for the decoded texel and for the
 * source texel alike (so a lossless encoding has no angular error).
 *
 * usage: bc5_bench [--runs N] [--no-exhaustive] NAME=IMAGE... */
#include "normalmap/bc5.h"
#include "bc5_stb.h"
#include "bench_squish.h"
#include "bumpview.h"

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define CROP 256
#define MAX_RUNS 64

typedef struct rg_image {
    uint32_t width, height, channels;
    const uint8_t *pixels;
} rg_image;

typedef enum encoder {
    OURS,
    OURS_BASELINE,
    OURS_2_THREADS,
    SQUISH,
    STB,
    MINMAX,
    EXHAUSTIVE,
    ENCODER_COUNT
} encoder;

static const char *encoder_names[ENCODER_COUNT] = {"ours",      "ours, SSE2", "ours, 2 threads", "libsquish",
                                                   "stb_dxt",   "min/max",    "exhaustive"};

typedef struct quality {
    double psnr[2];
    double angle_degrees;
} quality;

static double clock_ms(clockid_t clock)
{
    struct timespec t;
    clock_gettime(clock, &t);
    return (double)t.tv_sec * 1e3 + (double)t.tv_nsec * 1e-6;
}

static double now_ms(void) { return clock_ms(CLOCK_MONOTONIC); }

static int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void *checked_malloc(size_t bytes)
{
    void *p = malloc(bytes ? bytes : 1);
    if (!p) {
        fprintf(stderr, "bc5_bench: out of memory\n");
        exit(1);
    }
    return p;
}

static size_t block_bytes(const rg_image *image)
{
    return (size_t)((image->width + 3) / 4) * ((image->height + 3) / 4) * 16;
}

/* ---- encoders ----------------------------------------------------------------------------------- */

/* The per-block baselines over the image, with the same edge replication as ours. */
typedef void (*block_encoder)(const uint8_t values[16], uint8_t out[8]);

static void encode_by_blocks(const rg_image *image, block_encoder encode, uint8_t *blocks)
{
    uint32_t across = (image->width + 3) / 4, down = (image->height + 3) / 4;
    for (uint32_t by = 0; by < down; by++) {
        for (uint32_t bx = 0; bx < across; bx++) {
            uint8_t channel[2][16];
            for (uint32_t y = 0; y < 4; y++) {
                uint32_t sy = by * 4 + y < image->height ? by * 4 + y : image->height - 1;
                for (uint32_t x = 0; x < 4; x++) {
                    uint32_t sx = bx * 4 + x < image->width ? bx * 4 + x : image->width - 1;
                    const uint8_t *texel = image->pixels + ((size_t)sy * image->width + sx) * image->channels;
                    channel[0][4 * y + x] = texel[0];
                    channel[1][4 * y + x] = texel[1];
                }
            }
            uint8_t *block = blocks + ((size_t)by * across + bx) * 16;
            encode(channel[0], block);
            encode(channel[1], block + 8);
        }
    }
}

/* squish wants RGBA; the conversion is made once, outside the timing. */
static uint8_t *rgba_of(const rg_image *image)
{
    size_t texels = (size_t)image->width * image->height;
    uint8_t *rgba = checked_malloc(texels * 4);
    for (size_t i = 0; i < texels; i++) {
        rgba[4 * i] = image->pixels[i * image->channels];
        rgba[4 * i + 1] = image->pixels[i * image->channels + 1];
        rgba[4 * i + 2] = 0;
        rgba[4 * i + 3] = 255;
    }
    return rgba;
}

static void encode(encoder which, const rg_image *image, const uint8_t *rgba, uint8_t *blocks)
{
    switch (which) {
    case OURS: bvi_bc5_encode_image(image->pixels, image->width, image->height, image->channels, blocks, 1); break;
    case OURS_BASELINE:
        bvi_bc5_select_path(BVI_BC5_PATH_BASELINE);
        bvi_bc5_encode_image(image->pixels, image->width, image->height, image->channels, blocks, 1);
        bvi_bc5_select_path(BVI_BC5_PATH_BEST);
        break;
    case OURS_2_THREADS:
        bvi_bc5_encode_image(image->pixels, image->width, image->height, image->channels, blocks, 2);
        break;
    case SQUISH: bv_bench_squish_bc5(rgba, image->width, image->height, blocks); break;
    case STB: bench_stb_bc5_image(image->pixels, image->width, image->height, image->channels, blocks); break;
    case MINMAX: encode_by_blocks(image, bvi_bc4_encode_block_minmax, blocks); break;
    case EXHAUSTIVE: encode_by_blocks(image, bvi_bc4_encode_block_exhaustive, blocks); break;
    case ENCODER_COUNT: break;
    }
}

/* ---- quality ------------------------------------------------------------------------------------ */

static void normal_of(double r, double g, double n[3])
{
    double x = 2.0 * r - 1.0, y = 2.0 * g - 1.0;
    double z = sqrt(fmax(0.0, 1.0 - x * x - y * y));
    double length = sqrt(x * x + y * y + z * z);
    n[0] = x / length, n[1] = y / length, n[2] = z / length;
}

static double psnr_of(double squared_error, size_t count)
{
    double mse = squared_error / (double)count;
    return mse > 0 ? 10.0 * log10(255.0 * 255.0 / mse) : INFINITY;
}

static quality measure(const rg_image *image, const uint8_t *blocks, float *rg)
{
    bvi_bc5_decode_image(blocks, image->width, image->height, rg);
    size_t texels = (size_t)image->width * image->height;
    double squared[2] = {0, 0}, angles = 0;
    for (size_t i = 0; i < texels; i++) {
        const uint8_t *source = image->pixels + i * image->channels;
        for (int c = 0; c < 2; c++) {
            double e = rg[2 * i + c] * 255.0 - source[c];
            squared[c] += e * e;
        }
        double a[3], b[3];
        normal_of(source[0] / 255.0, source[1] / 255.0, a);
        normal_of(rg[2 * i], rg[2 * i + 1], b);
        double cosine = fmin(1.0, fmax(-1.0, a[0] * b[0] + a[1] * b[1] + a[2] * b[2]));
        angles += acos(cosine);
    }
    return (quality){{psnr_of(squared[0], texels), psnr_of(squared[1], texels)}, angles / (double)texels * 180.0 / M_PI};
}

/* ---- timing ------------------------------------------------------------------------------------- */

static double median_of(double *values, int count)
{
    qsort(values, (size_t)count, sizeof values[0], compare_doubles);
    return count % 2 ? values[count / 2] : 0.5 * (values[count / 2 - 1] + values[count / 2]);
}

/* Megapixels per second, by the wall clock and by the thread's CPU time, of the timed encoders
 * (OURS .. MINMAX), their runs in turns after a warm-up of each. */
typedef struct speeds {
    double wall[ENCODER_COUNT], cpu[ENCODER_COUNT];
} speeds;

static speeds time_encoders(const rg_image *image, const uint8_t *rgba, uint8_t *blocks, int runs)
{
    static double wall[ENCODER_COUNT][MAX_RUNS], cpu[ENCODER_COUNT][MAX_RUNS];
    for (int e = OURS; e < EXHAUSTIVE; e++) {
        encode((encoder)e, image, rgba, blocks);
    }
    for (int r = 0; r < runs; r++) {
        for (int e = OURS; e < EXHAUSTIVE; e++) {
            double started = now_ms(), started_cpu = clock_ms(CLOCK_THREAD_CPUTIME_ID);
            encode((encoder)e, image, rgba, blocks);
            cpu[e][r] = clock_ms(CLOCK_THREAD_CPUTIME_ID) - started_cpu;
            wall[e][r] = now_ms() - started;
        }
    }
    speeds out;
    double megapixels = (double)image->width * image->height * 1e-6;
    for (int e = OURS; e < EXHAUSTIVE; e++) {
        out.wall[e] = megapixels / (median_of(wall[e], runs) * 1e-3);
        out.cpu[e] = megapixels / (median_of(cpu[e], runs) * 1e-3);
    }
    return out;
}

/* ---- crops -------------------------------------------------------------------------------------- */

static uint64_t detail_of_tile(const rg_image *image, uint32_t x0, uint32_t y0)
{
    uint64_t detail = 0;
    for (uint32_t by = y0; by < y0 + CROP; by += 4) {
        for (uint32_t bx = x0; bx < x0 + CROP; bx += 4) {
            for (int c = 0; c < 2; c++) {
                int lo = 255, hi = 0;
                for (uint32_t y = by; y < by + 4; y++) {
                    for (uint32_t x = bx; x < bx + 4; x++) {
                        int v = image->pixels[((size_t)y * image->width + x) * image->channels + c];
                        lo = v < lo ? v : lo;
                        hi = v > hi ? v : hi;
                    }
                }
                detail += (uint64_t)(hi - lo);
            }
        }
    }
    return detail;
}

/* The most detailed tile on the 256-pixel grid, copied out (the whole image if it is smaller). */
static uint8_t *crop_of(const rg_image *image, rg_image *crop, uint32_t *x_out, uint32_t *y_out)
{
    uint32_t best_x = 0, best_y = 0;
    uint64_t best = 0;
    for (uint32_t y = 0; y + CROP <= image->height; y += CROP) {
        for (uint32_t x = 0; x + CROP <= image->width; x += CROP) {
            uint64_t detail = detail_of_tile(image, x, y);
            if (detail > best) {
                best = detail, best_x = x, best_y = y;
            }
        }
    }
    uint32_t w = image->width < CROP ? image->width : CROP, h = image->height < CROP ? image->height : CROP;
    uint8_t *pixels = checked_malloc((size_t)w * h * image->channels);
    for (uint32_t y = 0; y < h; y++) {
        memcpy(pixels + (size_t)y * w * image->channels,
               image->pixels + ((size_t)(best_y + y) * image->width + best_x) * image->channels,
               (size_t)w * image->channels);
    }
    *crop = (rg_image){w, h, image->channels, pixels};
    *x_out = best_x, *y_out = best_y;
    return pixels;
}

/* ---- the tables --------------------------------------------------------------------------------- */

static void print_rule(void)
{
    printf("|------------------------------------------|-----------------|---------|---------|---------|----------|----------|\n");
}

static speeds bench_whole(const char *name, const rg_image *image, int runs)
{
    uint8_t *blocks = checked_malloc(block_bytes(image));
    uint8_t *rgba = rgba_of(image);
    float *rg = checked_malloc((size_t)image->width * image->height * 2 * sizeof(float));
    char label[64];
    snprintf(label, sizeof label, "%s %ux%u", name, image->width, image->height);
    speeds timed = time_encoders(image, rgba, blocks, runs);
    for (int e = OURS; e < EXHAUSTIVE; e++) {
        encode((encoder)e, image, rgba, blocks);
        quality q = measure(image, blocks, rg);
        char cpu[16] = "-";
        if (e != OURS_2_THREADS) {
            snprintf(cpu, sizeof cpu, "%.1f", timed.cpu[e]);
        }
        printf("| %-40s | %-15s | %7.2f | %7.2f | %7.3f | %8.1f | %8s |\n", e == OURS ? label : "", encoder_names[e],
               q.psnr[0], q.psnr[1], q.angle_degrees, timed.wall[e], cpu);
        fflush(stdout);
    }
    free(rg), free(rgba), free(blocks);
    return timed;
}

/* Quality on the crop; returns the gaps of ours to the exhaustive optimum (dB, per channel). */
static void bench_crop(const char *name, const rg_image *image, bool exhaustive, double gaps[2])
{
    rg_image crop;
    uint32_t x0, y0;
    uint8_t *pixels = crop_of(image, &crop, &x0, &y0);
    uint8_t *blocks = checked_malloc(block_bytes(&crop));
    uint8_t *rgba = rgba_of(&crop);
    float *rg = checked_malloc((size_t)crop.width * crop.height * 2 * sizeof(float));
    quality q[ENCODER_COUNT];
    encoder order[] = {EXHAUSTIVE, OURS, SQUISH, STB, MINMAX};
    char label[64];
    snprintf(label, sizeof label, "%s @%u,%u", name, x0, y0);
    for (size_t i = exhaustive ? 0 : 1; i < sizeof order / sizeof order[0]; i++) {
        double started = now_ms();
        encode(order[i], &crop, rgba, blocks);
        double ms = now_ms() - started;
        q[order[i]] = measure(&crop, blocks, rg);
        char gap[2][16] = {"", ""};
        for (int c = 0; c < 2 && exhaustive; c++) {
            snprintf(gap[c], sizeof gap[c], "%+.3f", q[order[i]].psnr[c] - q[EXHAUSTIVE].psnr[c]);
        }
        printf("| %-40s | %-10s | %7.2f | %7.2f | %7.3f | %7s | %7s | %9.1f |\n", i == (exhaustive ? 0 : 1) ? label : "",
               encoder_names[order[i]], q[order[i]].psnr[0], q[order[i]].psnr[1], q[order[i]].angle_degrees, gap[0],
               gap[1], ms);
        fflush(stdout);
    }
    for (int c = 0; c < 2; c++) {
        gaps[c] = exhaustive ? q[EXHAUSTIVE].psnr[c] - q[OURS].psnr[c] : NAN;
    }
    free(rg), free(rgba), free(blocks), free(pixels);
}

typedef struct named_image {
    const char *name;
    bv_image image;
} named_image;

int main(int argc, char **argv)
{
    int runs = 5;
    bool exhaustive = true;
    named_image images[32];
    int count = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--runs") == 0 && i + 1 < argc) {
            runs = atoi(argv[++i]);
            runs = runs < 1 ? 1 : runs > MAX_RUNS ? MAX_RUNS : runs;
        } else if (strcmp(argv[i], "--no-exhaustive") == 0) {
            exhaustive = false;
        } else if (count < 32) {
            char *equals = strchr(argv[i], '=');
            const char *path = equals ? equals + 1 : argv[i];
            if (equals) {
                *equals = '\0';
            }
            images[count].name = argv[i];
            if (bv_image_read(path, &images[count].image) != BV_SUCCESS) {
                fprintf(stderr, "bc5_bench: %s: %s\n", path, bv_last_error());
                return 1;
            }
            if (images[count].image.channels < 2) {
                fprintf(stderr, "bc5_bench: %s has one channel; a normal map has at least two\n", path);
                return 1;
            }
            count++;
        }
    }
    if (count == 0) {
        fprintf(stderr, "usage: bc5_bench [--runs N] [--no-exhaustive] NAME=IMAGE...\n");
        return 2;
    }

    printf("BC5 on normal maps, whole images: PSNR per channel (dB), mean angular error of the decoded\n"
           "normal (degrees), megapixels per second by the wall clock and per CPU second of the encoding\n"
           "thread (medians of %d runs in turns; one thread unless said)\n\n", runs);
    printf("| %-40s | %-15s | %7s | %7s | %7s | %8s | %8s |\n", "image", "encoder", "R dB", "G dB", "angle", "Mpix/s",
           "CPU");
    print_rule();
    static speeds timed[32];
    for (int i = 0; i < count; i++) {
        const bv_image *b = &images[i].image;
        rg_image image = {(uint32_t)b->width, (uint32_t)b->height, (uint32_t)b->channels, b->pixels};
        timed[i] = bench_whole(images[i].name, &image, runs);
    }

    printf("\nThe most detailed 256x256 tile of each (origin after @): gap = PSNR - exhaustive PSNR (dB);\n"
           "ms = one encoding of the crop, one thread\n\n");
    printf("| %-40s | %-10s | %7s | %7s | %7s | %7s | %7s | %9s |\n", "crop", "encoder", "R dB", "G dB", "angle",
           "gap R", "gap G", "ms");
    printf("|------------------------------------------|------------|---------|---------|---------|---------|---------|-----------|\n");
    double worst = -INFINITY, sum = 0;
    for (int i = 0; i < count; i++) {
        const bv_image *b = &images[i].image;
        rg_image image = {(uint32_t)b->width, (uint32_t)b->height, (uint32_t)b->channels, b->pixels};
        double gaps[2];
        bench_crop(images[i].name, &image, exhaustive, gaps);
        for (int c = 0; c < 2; c++) {
            worst = fmax(worst, gaps[c]);
            sum += gaps[c];
        }
    }
    if (exhaustive) {
        printf("\nours against the exhaustive optimum on the crops: worst gap %.3f dB, mean gap %.3f dB "
               "(target: within 0.1 dB)\n", worst, sum / (2.0 * count));
    }
    printf("\nSpeed on one thread, megapixels per CPU second (target: 50 for ours), and ours / stb_dxt\n\n");
    printf("| %-40s | %8s | %10s | %8s | %9s | %13s |\n", "image", "ours", "ours, SSE2", "stb_dxt", "libsquish",
           "ours/stb_dxt");
    printf("|------------------------------------------|----------|------------|----------|-----------|---------------|\n");
    double slowest = INFINITY;
    for (int i = 0; i < count; i++) {
        const speeds *t = &timed[i];
        printf("| %-40s | %8.1f | %10.1f | %8.1f | %9.1f | %13.2f |\n", images[i].name, t->cpu[OURS],
               t->cpu[OURS_BASELINE], t->cpu[STB], t->cpu[SQUISH], t->cpu[OURS] / t->cpu[STB]);
        slowest = fmin(slowest, t->cpu[OURS]);
    }
    printf("\nslowest map for ours: %.1f Mpix/s per CPU second on one thread (target: at least 50)\n", slowest);
    for (int i = 0; i < count; i++) {
        bv_image_free(&images[i].image);
    }
    return 0;
}
