/* Our BC5 (RGTC2) encoder (viewer/src/bc5.c): known answers, the decoder against hand-computed
 * palettes, round trips never worse than the min/max encoder, the image functions, and the shared
 * normal maps.
 *
 * usage: test_bc5 GROUP [ASSETS_DIR]
 *   GROUP: known_answers | decoder | never_worse | image | assets | digest | paths
 * digest prints a hash of the encodings of 100,000 random blocks: formats.bc5_scalar_matches
 * requires the SSE2 and scalar builds to print the same. paths compares the SSE2 and AVX2 builds
 * of the search in this binary (exit 77, skipped, without AVX2), on those blocks and on three of
 * the shared normal maps where ASSETS_DIR has them.
 * assets exits 77 (ctest: skipped) when ASSETS_DIR is absent. Built a second time with
 * BV_BC5_SCALAR (bc5.c without its SSE2 path, and without the image reading of the core library),
 * where assets is left out. */
#include "normalmap/bc5.h"
#include "bumpview.h"
#include "check.h"

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define SKIP_CODE 77
/* Squared error (8-bit units) below which a block counts as exact (rounding of doubles only). */
#define EXACT 1e-9

/* ---- helpers ---------------------------------------------------------------------------------- */

/* A small deterministic generator (xorshift32), so that every run sees the same blocks. */
static uint32_t random_state = 2463534242u;
static uint32_t next_random(void)
{
    random_state ^= random_state << 13;
    random_state ^= random_state >> 17;
    random_state ^= random_state << 5;
    return random_state;
}
static int random_below(int n) { return (int)(next_random() % (uint32_t)n); }

static void exact_palette(const uint8_t block[8], double palette[8]);
static int code_of(const uint8_t block[8], int texel);

/* Squared error of a BC4 block against the values, in 8-bit units, from the exact palette in
 * doubles (the decoder's floats would blur differences of 1/1225, the smallest there are; the
 * decoder group checks the floats against the same palette). */
static double block_error(const uint8_t values[16], const uint8_t block[8])
{
    double palette[8], total = 0;
    exact_palette(block, palette);
    for (int i = 0; i < 16; i++) {
        double e = palette[code_of(block, i)] * 255.0 - values[i];
        total += e * e;
    }
    return total;
}

static bool is_eight_value_mode(const uint8_t block[8]) { return block[0] > block[1]; }

static int code_of(const uint8_t block[8], int texel)
{
    uint64_t bits = 0;
    for (int b = 0; b < 6; b++) {
        bits |= (uint64_t)block[2 + b] << (8 * b);
    }
    return (int)((bits >> (3 * texel)) & 7);
}

/* The palette of a block as exact fractions numerator / denominator of 1.0 (the specification's
 * table, computed here independently of the decoder). */
static void exact_palette(const uint8_t block[8], double palette[8])
{
    double e0 = block[0], e1 = block[1];
    palette[0] = e0 / 255.0;
    palette[1] = e1 / 255.0;
    if (block[0] > block[1]) {
        for (int i = 2; i < 8; i++) {
            palette[i] = ((8 - i) * e0 + (i - 1) * e1) / (7.0 * 255.0);
        }
    } else {
        for (int i = 2; i < 6; i++) {
            palette[i] = ((6 - i) * e0 + (i - 1) * e1) / (5.0 * 255.0);
        }
        palette[6] = 0.0;
        palette[7] = 1.0;
    }
}

/* Whether every texel takes a nearest entry of its block's palette. */
static bool codes_are_nearest(const uint8_t values[16], const uint8_t block[8])
{
    double palette[8];
    exact_palette(block, palette);
    for (int i = 0; i < 16; i++) {
        double v = values[i] / 255.0, chosen = fabs(palette[code_of(block, i)] - v);
        for (int c = 0; c < 8; c++) {
            if (fabs(palette[c] - v) < chosen - 1e-12) {
                return false;
            }
        }
    }
    return true;
}

static void fill(uint8_t values[16], uint8_t value) { memset(values, value, 16); }

/* ---- known answers ---------------------------------------------------------------------------- */

static void known_constant(void)
{
    static const uint8_t levels[] = {0, 1, 77, 128, 254, 255};
    for (size_t l = 0; l < sizeof levels; l++) {
        uint8_t values[16], block[8];
        fill(values, levels[l]);
        bvi_bc4_encode_block(values, block);
        /* Both endpoints on the value, every code 0: exact, whichever mode e0 = e1 selects. */
        const uint8_t expected[8] = {levels[l], levels[l], 0, 0, 0, 0, 0, 0};
        CHECK(memcmp(block, expected, 8) == 0, "constant %u: block %u %u %u...", levels[l], block[0], block[1], block[2]);
        CHECK(block_error(values, block) < EXACT, "constant %u: not exact", levels[l]);
    }
}

static void known_two_values(void)
{
    uint8_t values[16], block[8];
    for (int i = 0; i < 16; i++) {
        values[i] = (i * 7) % 3 ? 200 : 10;
    }
    bvi_bc4_encode_block(values, block);
    CHECK(block_error(values, block) < EXACT, "two values: error %g", block_error(values, block));
    CHECK(is_eight_value_mode(block) && block[0] == 200 && block[1] == 10, "two values: endpoints %u %u", block[0],
          block[1]);
    for (int i = 0; i < 16; i++) {
        CHECK(code_of(block, i) == (values[i] == 200 ? 0 : 1), "two values: texel %d has code %d", i, code_of(block, i));
    }
}

/* 16 values evenly over 0..255: no palette holds them all; ours must match the exhaustive optimum. */
static void known_full_range(void)
{
    uint8_t values[16], ours[8], optimum[8], minmax[8];
    for (int i = 0; i < 16; i++) {
        values[i] = (uint8_t)(17 * i);
    }
    bvi_bc4_encode_block(values, ours);
    bvi_bc4_encode_block_exhaustive(values, optimum);
    bvi_bc4_encode_block_minmax(values, minmax);
    double e = block_error(values, ours), best = block_error(values, optimum);
    CHECK(e <= block_error(values, minmax) + 1e-9, "full range: %g worse than min/max %g", e, block_error(values, minmax));
    CHECK(e <= best * 1.02 + 1e-9, "full range: %g against the optimum %g", e, best);
    CHECK(codes_are_nearest(values, ours), "full range: a code is not the nearest");
}

static void known_extremes(void)
{
    uint8_t values[16], block[8];
    /* 0 and 255 mixed: the 6-value mode's explicit entries, codes 6 and 7, exact. */
    for (int i = 0; i < 16; i++) {
        values[i] = i % 3 ? 255 : 0;
    }
    bvi_bc4_encode_block(values, block);
    CHECK(!is_eight_value_mode(block), "0 and 255: the 8-value mode (%u > %u)", block[0], block[1]);
    CHECK(block_error(values, block) < EXACT, "0 and 255: error %g", block_error(values, block));
    for (int i = 0; i < 16; i++) {
        CHECK(code_of(block, i) == (values[i] ? 7 : 6), "0 and 255: texel %d has code %d", i, code_of(block, i));
    }
    /* All 0 and all 255 are constant blocks. */
    fill(values, 0);
    bvi_bc4_encode_block(values, block);
    CHECK(block_error(values, block) < EXACT, "all 0: error %g", block_error(values, block));
    fill(values, 255);
    bvi_bc4_encode_block(values, block);
    CHECK(block_error(values, block) < EXACT, "all 255: error %g", block_error(values, block));
}

static void known_mode_choice(void)
{
    uint8_t values[16], block[8];
    /* Mid values with one 0 and one 255: only the 6-value mode serves both outliers exactly. */
    for (int i = 0; i < 16; i++) {
        values[i] = (uint8_t)(120 + i);
    }
    values[3] = 0, values[12] = 255;
    bvi_bc4_encode_block(values, block);
    CHECK(!is_eight_value_mode(block), "outliers 0 and 255: the 8-value mode (%u > %u)", block[0], block[1]);
    CHECK(code_of(block, 3) == 6 && code_of(block, 12) == 7, "outliers: codes %d, %d", code_of(block, 3),
          code_of(block, 12));
    CHECK(block_error(values, block) < 20.0, "outliers: error %g", block_error(values, block));
    /* Eight consecutive levels: the 8-value mode with unit steps, exact. */
    for (int i = 0; i < 16; i++) {
        values[i] = (uint8_t)(100 + i % 8);
    }
    bvi_bc4_encode_block(values, block);
    CHECK(is_eight_value_mode(block), "8 levels: the 6-value mode (%u <= %u)", block[0], block[1]);
    CHECK(block_error(values, block) < EXACT, "8 levels: error %g", block_error(values, block));
    /* A gradient in steps of 7 over 4 levels: a stretched palette makes it exact. */
    for (int i = 0; i < 16; i++) {
        values[i] = (uint8_t)(47 + 7 * (i % 4));
    }
    bvi_bc4_encode_block(values, block);
    CHECK(block_error(values, block) < EXACT, "steps of 7: error %g (endpoints %u %u)", block_error(values, block),
          block[0], block[1]);
}

/* ---- the decoder ------------------------------------------------------------------------------ */

static void pack_codes(const int codes[16], uint8_t block[8])
{
    uint64_t bits = 0;
    for (int i = 0; i < 16; i++) {
        bits |= (uint64_t)codes[i] << (3 * i);
    }
    for (int b = 0; b < 6; b++) {
        block[2 + b] = (uint8_t)(bits >> (8 * b));
    }
}

static void decoder(void)
{
    int codes[16];
    for (int i = 0; i < 16; i++) {
        codes[i] = i < 8 ? i : 15 - i;
    }
    /* e0 = 200 > e1 = 10: code i in 2..7 is ((8 - i) 200 + (i - 1) 10) / 7, over 255. */
    static const double eight[8] = {200.0 / 255, 10.0 / 255, 1210.0 / 1785, 1020.0 / 1785,
                                    830.0 / 1785, 640.0 / 1785, 450.0 / 1785, 260.0 / 1785};
    /* e0 = 10 <= e1 = 200: code i in 2..5 is ((6 - i) 10 + (i - 1) 200) / 5, over 255; 6 is 0, 7 is 1. */
    static const double six[8] = {10.0 / 255, 200.0 / 255, 240.0 / 1275, 430.0 / 1275, 620.0 / 1275, 810.0 / 1275,
                                  0.0, 1.0};
    uint8_t block[8] = {200, 10};
    pack_codes(codes, block);
    float out[16];
    bvi_bc4_decode_block(block, out);
    for (int i = 0; i < 16; i++) {
        CHECK(out[i] == (float)eight[codes[i]], "8-value texel %d: %.9g, not %.9g", i, out[i], eight[codes[i]]);
    }
    block[0] = 10, block[1] = 200;
    bvi_bc4_decode_block(block, out);
    for (int i = 0; i < 16; i++) {
        CHECK(out[i] == (float)six[codes[i]], "6-value texel %d: %.9g, not %.9g", i, out[i], six[codes[i]]);
    }
    /* Bit order by hand: code 1 everywhere is the 48 bits 001 repeated, 0x249249249249. */
    const uint8_t ones[8] = {90, 30, 0x49, 0x92, 0x24, 0x49, 0x92, 0x24};
    bvi_bc4_decode_block(ones, out);
    for (int i = 0; i < 16; i++) {
        CHECK(out[i] == (float)(30.0 / 255), "code 1 texel %d: %.9g", i, out[i]);
    }
    /* Texel 5 (x = 1, y = 1) alone on code 7: bits 15..17. */
    const uint8_t one_texel[8] = {90, 30, 0x00, 0x80, 0x03, 0, 0, 0};
    bvi_bc4_decode_block(one_texel, out);
    for (int i = 0; i < 16; i++) {
        float expected = (float)(i == 5 ? (90.0 + 6 * 30.0) / 1785 : 90.0 / 255);
        CHECK(out[i] == expected, "one texel: texel %d %.9g, not %.9g", i, out[i], expected);
    }
    /* Random blocks: every texel is the exact entry rounded once to float. */
    for (int n = 0; n < 2000; n++) {
        uint8_t random[8];
        for (int b = 0; b < 8; b++) {
            random[b] = (uint8_t)next_random();
        }
        double palette[8];
        exact_palette(random, palette);
        bvi_bc4_decode_block(random, out);
        int wrong = 0;
        for (int i = 0; i < 16; i++) {
            wrong += out[i] != (float)palette[code_of(random, i)];
        }
        CHECK(wrong == 0, "random block %u %u: %d texels off the exact palette", random[0], random[1], wrong);
    }
    /* Equal endpoints are the 6-value mode: code 7 is 1.0 even for e0 = e1 = 0. */
    const uint8_t equal[8] = {0, 0, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
    bvi_bc4_decode_block(equal, out);
    CHECK(out[0] == 1.0f && out[15] == 1.0f, "e0 = e1, code 7: %g", out[0]);
}

/* ---- round trips against min/max -------------------------------------------------------------- */

typedef enum block_kind { UNIFORM, NARROW, GRADIENT, CLUSTERS, OUTLIERS, NOISY, KIND_COUNT } block_kind;

static void random_block(block_kind kind, uint8_t values[16])
{
    int base = random_below(256), spread = 1 + random_below(64);
    for (int i = 0; i < 16; i++) {
        int v = 0;
        switch (kind) {
        case UNIFORM: v = random_below(256); break;
        case NARROW: v = base + random_below(spread) - spread / 2; break;
        case GRADIENT: v = base + (spread / 8 + 1) * ((i % 4) + (i / 4)) - 3 * spread / 4; break;
        case CLUSTERS: v = (random_below(2) ? base : base + spread) + random_below(3) - 1; break;
        case OUTLIERS: v = random_below(8) == 0 ? (random_below(2) ? random_below(6) : 250 + random_below(6))
                                                : base + random_below(spread) - spread / 2;
            break;
        case NOISY: v = 128 + (int)((next_random() % 61) - 30) * (int)((next_random() % 61) - 30) / 15; break;
        case KIND_COUNT: break;
        }
        values[i] = (uint8_t)(v < 0 ? 0 : v > 255 ? 255 : v);
    }
}

static void never_worse(void)
{
    static const char *names[KIND_COUNT] = {"uniform", "narrow", "gradient", "clusters", "outliers", "noisy"};
    for (int kind = 0; kind < KIND_COUNT; kind++) {
        int worse = 0, not_nearest = 0, beats_optimum = 0;
        double ours_total = 0, minmax_total = 0, optimum_total = 0, ours_checked = 0;
        for (int n = 0; n < 4000; n++) {
            uint8_t values[16], ours[8], minmax[8];
            random_block((block_kind)kind, values);
            bvi_bc4_encode_block(values, ours);
            bvi_bc4_encode_block_minmax(values, minmax);
            double e = block_error(values, ours), m = block_error(values, minmax);
            worse += e > m + 1e-9;
            not_nearest += !codes_are_nearest(values, ours);
            ours_total += e, minmax_total += m;
            if (n % 200 == 0) {
                /* The exhaustive search is slow: a sample of the blocks. */
                uint8_t optimum[8];
                bvi_bc4_encode_block_exhaustive(values, optimum);
                double o = block_error(values, optimum);
                beats_optimum += e < o - 1e-6;
                optimum_total += o, ours_checked += e;
            }
        }
        CHECK(worse == 0, "%s: %d of 4000 blocks worse than min/max", names[kind], worse);
        CHECK(not_nearest == 0, "%s: %d blocks with a code not the nearest", names[kind], not_nearest);
        CHECK(beats_optimum == 0, "%s: %d blocks better than the exhaustive optimum", names[kind], beats_optimum);
        printf("%-9s error ours / min/max %.3f, ours / optimum %.4f (sample of 20)\n", names[kind],
               minmax_total > 0 ? ours_total / minmax_total : 1.0, optimum_total > 0 ? ours_checked / optimum_total : 1.0);
    }
}

/* ---- images ----------------------------------------------------------------------------------- */

static uint8_t *random_image(uint32_t width, uint32_t height, uint32_t channels)
{
    uint8_t *pixels = malloc((size_t)width * height * channels);
    for (uint32_t y = 0; y < height; y++) {
        for (uint32_t x = 0; x < width; x++) {
            for (uint32_t c = 0; c < channels; c++) {
                /* A smooth slope with noise, like a normal map's. */
                int v = (int)(128 + 40 * sin(0.3 * x + c) + 30 * cos(0.2 * y)) + random_below(9) - 4;
                pixels[((size_t)y * width + x) * channels + c] = (uint8_t)(v < 0 ? 0 : v > 255 ? 255 : v);
            }
        }
    }
    return pixels;
}

/* The blocks as the specification lays them out, built one by one from replicated edges. */
static void expected_blocks(const uint8_t *pixels, uint32_t width, uint32_t height, uint32_t channels, uint8_t *blocks)
{
    uint32_t across = (width + 3) / 4, down = (height + 3) / 4;
    for (uint32_t by = 0; by < down; by++) {
        for (uint32_t bx = 0; bx < across; bx++) {
            uint8_t red[16], green[16];
            for (uint32_t i = 0; i < 16; i++) {
                uint32_t x = bx * 4 + i % 4, y = by * 4 + i / 4;
                x = x < width ? x : width - 1;
                y = y < height ? y : height - 1;
                red[i] = pixels[((size_t)y * width + x) * channels];
                green[i] = pixels[((size_t)y * width + x) * channels + 1];
            }
            bvi_bc4_encode_block(red, blocks + ((size_t)by * across + bx) * 16);
            bvi_bc4_encode_block(green, blocks + ((size_t)by * across + bx) * 16 + 8);
        }
    }
}

static void image_size(uint32_t width, uint32_t height, uint32_t channels)
{
    uint8_t *pixels = random_image(width, height, channels);
    size_t count = (size_t)((width + 3) / 4) * ((height + 3) / 4), bytes = count * 16;
    uint8_t *blocks = malloc(bytes + 16), *expected = malloc(bytes);
    memset(blocks, 0xA5, bytes + 16);
    bvi_bc5_encode_image(pixels, width, height, channels, blocks, 0);
    expected_blocks(pixels, width, height, channels, expected);
    CHECK(memcmp(blocks, expected, bytes) == 0, "%ux%u x%u: blocks differ from block-by-block encoding", width, height,
          channels);
    bool untouched = true;
    for (int i = 0; i < 16; i++) {
        untouched = untouched && blocks[bytes + i] == 0xA5;
    }
    CHECK(untouched, "%ux%u: bytes written past the %zu blocks", width, height, count);

    float *rg = malloc((size_t)width * height * 2 * sizeof(float));
    bvi_bc5_decode_image(blocks, width, height, rg);
    double worst = 0;
    for (size_t i = 0; i < (size_t)width * height; i++) {
        for (int c = 0; c < 2; c++) {
            worst = fmax(worst, fabs(rg[2 * i + c] * 255.0 - pixels[i * channels + c]));
        }
    }
    /* Ranges here are under 100: no texel is more than half a step (of 7) off. */
    CHECK(worst <= 100.0 / 14.0, "%ux%u: a texel decodes %g off", width, height, worst);
    free(rg), free(expected), free(blocks), free(pixels);
}

static void image_one_texel(void)
{
    const uint8_t pixel[2] = {12, 250};
    uint8_t blocks[16];
    bvi_bc5_encode_image(pixel, 1, 1, 2, blocks, 1);
    float rg[2];
    bvi_bc5_decode_image(blocks, 1, 1, rg);
    CHECK(rg[0] == (float)(12.0 / 255) && rg[1] == (float)(250.0 / 255), "1x1: decoded %g %g", rg[0] * 255, rg[1] * 255);
}

static void image_threads(void)
{
    uint32_t width = 131, height = 69, channels = 3;
    uint8_t *pixels = random_image(width, height, channels);
    size_t bytes = (size_t)((width + 3) / 4) * ((height + 3) / 4) * 16;
    uint8_t *one = malloc(bytes), *two = malloc(bytes), *cores = malloc(bytes), *three = malloc(bytes);
    bvi_bc5_encode_image(pixels, width, height, channels, one, 1);
    bvi_bc5_encode_image(pixels, width, height, channels, two, 2);
    bvi_bc5_encode_image(pixels, width, height, channels, cores, 0);
    bvi_bc5_encode_image(pixels, width, height, channels, three, 3);
    CHECK(memcmp(one, two, bytes) == 0, "1 and 2 threads differ");
    CHECK(memcmp(one, cores, bytes) == 0, "1 thread and one per core differ");
    CHECK(memcmp(one, three, bytes) == 0, "1 and 3 threads differ");
    free(three), free(cores), free(two), free(one), free(pixels);
}

static void image(void)
{
    image_one_texel();
    image_size(3, 5, 2);
    image_size(5, 3, 2);
    image_size(3, 5, 4);
    image_size(8, 8, 3);
    image_size(17, 9, 2);
    image_threads();
}

/* ---- the shared normal maps ------------------------------------------------------------------- */
#ifndef BV_BC5_SCALAR

static double psnr(const uint8_t *pixels, uint32_t width, uint32_t height, uint32_t channels, const float *rg, int c)
{
    double total = 0;
    for (size_t i = 0; i < (size_t)width * height; i++) {
        double e = rg[2 * i + c] * 255.0 - pixels[i * channels + c];
        total += e * e;
    }
    double mse = total / ((double)width * height);
    return mse > 0 ? 10.0 * log10(255.0 * 255.0 / mse) : INFINITY;
}

typedef void (*image_encoder)(const uint8_t *, uint32_t, uint32_t, uint32_t, uint8_t *);

static void encode_minmax(const uint8_t *pixels, uint32_t width, uint32_t height, uint32_t channels, uint8_t *blocks)
{
    uint32_t across = (width + 3) / 4;
    for (uint32_t b = 0; b < across * ((height + 3) / 4); b++) {
        uint8_t rg[2][16];
        for (int i = 0; i < 16; i++) {
            uint32_t x = (b % across) * 4 + (uint32_t)i % 4, y = (b / across) * 4 + (uint32_t)i / 4;
            x = x < width ? x : width - 1;
            y = y < height ? y : height - 1;
            rg[0][i] = pixels[((size_t)y * width + x) * channels];
            rg[1][i] = pixels[((size_t)y * width + x) * channels + 1];
        }
        bvi_bc4_encode_block_minmax(rg[0], blocks + (size_t)b * 16);
        bvi_bc4_encode_block_minmax(rg[1], blocks + (size_t)b * 16 + 8);
    }
}

/* On each normal map: threads change nothing, ours beats min/max by at least 1 dB per channel,
 * and on a 64x64 crop stays within 0.25 dB of the exhaustive optimum. */
static void assets(const char *dir)
{
    static const char *maps[] = {"DamagedHelmet/glTF/Default_normal.jpg",
                                 "NormalTangentMirrorTest/glTF/NormalTangentTest_Normal.png",
                                 "Avocado/glTF-Draco/Avocado_normal.png"};
    for (size_t m = 0; m < sizeof maps / sizeof maps[0]; m++) {
        char path[2048];
        snprintf(path, sizeof path, "%s/%s", dir, maps[m]);
        bv_image image;
        if (bv_image_read(path, &image) != BV_SUCCESS) {
            CHECK(false, "%s: %s", path, bv_last_error());
            continue;
        }
        uint32_t w = (uint32_t)image.width, h = (uint32_t)image.height, ch = (uint32_t)image.channels;
        size_t bytes = (size_t)((w + 3) / 4) * ((h + 3) / 4) * 16;
        uint8_t *ours = malloc(bytes), *two = malloc(bytes), *minmax = malloc(bytes);
        float *rg = malloc((size_t)w * h * 2 * sizeof(float));
        bvi_bc5_encode_image(image.pixels, w, h, ch, ours, 1);
        bvi_bc5_encode_image(image.pixels, w, h, ch, two, 2);
        CHECK(memcmp(ours, two, bytes) == 0, "%s: 1 and 2 threads differ", maps[m]);
        encode_minmax(image.pixels, w, h, ch, minmax);
        double p_ours[2], p_minmax[2];
        bvi_bc5_decode_image(ours, w, h, rg);
        p_ours[0] = psnr(image.pixels, w, h, ch, rg, 0), p_ours[1] = psnr(image.pixels, w, h, ch, rg, 1);
        bvi_bc5_decode_image(minmax, w, h, rg);
        p_minmax[0] = psnr(image.pixels, w, h, ch, rg, 0), p_minmax[1] = psnr(image.pixels, w, h, ch, rg, 1);
        for (int c = 0; c < 2; c++) {
            CHECK(p_ours[c] >= p_minmax[c] + 1.0, "%s channel %d: %.2f dB against min/max %.2f", maps[m], c, p_ours[c],
                  p_minmax[c]);
        }
        printf("%s: ours %.2f / %.2f dB, min/max %.2f / %.2f dB\n", maps[m], p_ours[0], p_ours[1], p_minmax[0],
               p_minmax[1]);

        /* A 64x64 crop from the middle against the exhaustive optimum. */
        uint32_t x0 = w / 2 - 32, y0 = h / 2 - 32;
        double gap[2] = {0, 0}, error[2][2] = {{0, 0}, {0, 0}};
        for (uint32_t by = y0; by < y0 + 64; by += 4) {
            for (uint32_t bx = x0; bx < x0 + 64; bx += 4) {
                for (int c = 0; c < 2; c++) {
                    uint8_t values[16], block[8], optimum[8];
                    for (int i = 0; i < 16; i++) {
                        values[i] = image.pixels[((size_t)(by + (uint32_t)i / 4) * w + bx + (uint32_t)i % 4) * ch + c];
                    }
                    bvi_bc4_encode_block(values, block);
                    bvi_bc4_encode_block_exhaustive(values, optimum);
                    error[c][0] += block_error(values, block);
                    error[c][1] += block_error(values, optimum);
                }
            }
        }
        for (int c = 0; c < 2; c++) {
            gap[c] = error[c][1] > 0 ? 10.0 * log10(error[c][0] / error[c][1]) : 0.0;
            CHECK(gap[c] <= 0.25, "%s channel %d: %.3f dB from the optimum on the middle 64x64", maps[m], c, gap[c]);
        }
        printf("  middle 64x64: %.3f / %.3f dB from the exhaustive optimum\n", gap[0], gap[1]);
        free(rg), free(minmax), free(two), free(ours);
        bv_image_free(&image);
    }
}
#endif

static uint64_t digest_of_blocks(void)
{
    uint64_t hash = 1469598103934665603u; /* FNV-1a */
    random_state = 2463534242u;
    for (int n = 0; n < 100000; n++) {
        uint8_t values[16], block[8];
        random_block((block_kind)(n % KIND_COUNT), values);
        bvi_bc4_encode_block(values, block);
        for (int b = 0; b < 8; b++) {
            hash = (hash ^ block[b]) * 1099511628211u;
        }
    }
    return hash;
}

static void digest(void) { printf("%016llx\n", (unsigned long long)digest_of_blocks()); }

#ifndef BV_BC5_SCALAR
/* The baseline (SSE2) and AVX2 builds of the search: the same blocks for 100,000 random blocks and
 * for the shared normal maps' images. Returns false (skipped) where the processor lacks AVX2. */
static bool paths(const char *dir)
{
    if (!bvi_bc5_select_path(BVI_BC5_PATH_AVX2)) {
        return false;
    }
    uint64_t avx2 = digest_of_blocks();
    bvi_bc5_select_path(BVI_BC5_PATH_BASELINE);
    uint64_t baseline = digest_of_blocks();
    CHECK(avx2 == baseline, "random blocks: AVX2 %016llx, baseline %016llx", (unsigned long long)avx2,
          (unsigned long long)baseline);
    static const char *maps[] = {"TextureTransformMultiTest/glTF/TestMap_Normal.png",
                                 "ClearCoatTest/glTF/PlasticWrap_normals.jpg", "ClearCoatTest/glTF/RibsNormal.png"};
    for (size_t m = 0; dir && m < sizeof maps / sizeof maps[0]; m++) {
        char path[2048];
        snprintf(path, sizeof path, "%s/%s", dir, maps[m]);
        bv_image image;
        if (bv_image_read(path, &image) != BV_SUCCESS) {
            continue; /* the assets group checks that they read */
        }
        uint32_t w = (uint32_t)image.width, h = (uint32_t)image.height, ch = (uint32_t)image.channels;
        size_t bytes = (size_t)((w + 3) / 4) * ((h + 3) / 4) * 16;
        uint8_t *one = malloc(bytes), *other = malloc(bytes);
        bvi_bc5_select_path(BVI_BC5_PATH_AVX2);
        bvi_bc5_encode_image(image.pixels, w, h, ch, one, 2);
        bvi_bc5_select_path(BVI_BC5_PATH_BASELINE);
        bvi_bc5_encode_image(image.pixels, w, h, ch, other, 1);
        CHECK(memcmp(one, other, bytes) == 0, "%s: the AVX2 and baseline blocks differ", maps[m]);
        free(other), free(one);
        bv_image_free(&image);
    }
    bvi_bc5_select_path(BVI_BC5_PATH_BEST);
    return true;
}
#endif

int main(int argc, char **argv)
{
    const char *group = argc > 1 ? argv[1] : "";
    if (strcmp(group, "known_answers") == 0) {
        known_constant();
        known_two_values();
        known_full_range();
        known_extremes();
        known_mode_choice();
    } else if (strcmp(group, "decoder") == 0) {
        decoder();
    } else if (strcmp(group, "never_worse") == 0) {
        never_worse();
    } else if (strcmp(group, "image") == 0) {
        image();
    } else if (strcmp(group, "digest") == 0) {
        digest();
        return 0;
#ifndef BV_BC5_SCALAR
    } else if (strcmp(group, "paths") == 0) {
        struct stat info;
        if (!paths(argc > 2 && stat(argv[2], &info) == 0 && S_ISDIR(info.st_mode) ? argv[2] : NULL)) {
            printf("SKIP: this processor has no AVX2, so there is one path only\n");
            return SKIP_CODE;
        }
    } else if (strcmp(group, "assets") == 0) {
        struct stat info;
        if (argc < 3 || stat(argv[2], &info) != 0 || !S_ISDIR(info.st_mode)) {
            printf("SKIP: the shared Khronos assets are not at %s (see tests/CMakeLists.txt, BV_ASSETS_DIR)\n",
                   argc > 2 ? argv[2] : "(no folder given)");
            return SKIP_CODE;
        }
        assets(argv[2]);
#endif
    } else {
        fprintf(stderr, "usage: test_bc5 known_answers|decoder|never_worse|image|assets|digest|paths [ASSETS_DIR]\n");
        return 2;
    }
    return check_exit_code();
}
