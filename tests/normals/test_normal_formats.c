/* Normal-map storage formats on the CPU: each format's error bound on uniformly spread
 * hemisphere directions, mip chains of renormalized means, and odd inputs (1 to 4 channels,
 * 1x1 and 3x5 sizes, a grey height map). The GPU's own decode is checked by tests/encode. */
#include "check.h"
#include "normalmap/normal_formats.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

static double angle_deg(const float a[3], const float b[3])
{
    double dot = (double)a[0] * b[0] + (double)a[1] * b[1] + (double)a[2] * b[2];
    double cross[3] = {(double)a[1] * b[2] - (double)a[2] * b[1], (double)a[2] * b[0] - (double)a[0] * b[2],
                       (double)a[0] * b[1] - (double)a[1] * b[0]};
    double sine = sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]);
    return atan2(sine, dot) * 180.0 / PI;
}

/* A one-level chain of directions spread uniformly over the upper hemisphere: a Fibonacci
 * spiral, so that every region, the horizon included, is covered evenly. */
static bvi_normal_chain hemisphere_chain(int side)
{
    bvi_normal_chain chain = {.level_count = 1};
    size_t n = (size_t)side * (size_t)side;
    bvi_normal_level *level = &chain.levels[0];
    *level = (bvi_normal_level){side, side, malloc(n * 3 * sizeof(float)), NULL};
    const double golden = PI * (3.0 - sqrt(5.0));
    for (size_t i = 0; i < n; i++) {
        double z = 1.0 - ((double)i + 0.5) / (double)n; /* uniform in z: uniform in area */
        double r = sqrt(1.0 - z * z), phi = golden * (double)i;
        level->normals[3 * i] = (float)(r * cos(phi));
        level->normals[3 * i + 1] = (float)(r * sin(phi));
        level->normals[3 * i + 2] = (float)z;
    }
    return chain;
}

static void free_test_chain(bvi_normal_chain *chain)
{
    free(chain->levels[0].normals);
}

typedef struct error_stats {
    double mean, max;
} error_stats;

static error_stats format_error(const bvi_normal_chain *chain, bv_normal_format format)
{
    bvi_encoded_map map;
    error_stats stats = {0.0, 0.0};
    if (bvi_normal_map_encode(NULL, chain, format, 0, &map) != BV_SUCCESS) {
        CHECK(false, "%s: encoding failed: %s", bv_normal_format_name(format), bv_last_error());
        return stats;
    }
    const bvi_normal_level *level = &chain->levels[0];
    size_t n = (size_t)level->width * (size_t)level->height;
    float *decoded = malloc(n * 3 * sizeof(float));
    bvi_normal_level_decode(format, &map.levels[0], decoded);
    for (size_t i = 0; i < n; i++) {
        double a = angle_deg(&decoded[3 * i], &level->normals[3 * i]);
        stats.mean += a / (double)n;
        stats.max = a > stats.max ? a : stats.max;
    }
    free(decoded);
    bvi_encoded_map_free(&map);
    return stats;
}

/* The bounds of the encodings themselves (all at level 0, exact input). */
static void test_error_bounds(void)
{
    bvi_normal_chain chain = hemisphere_chain(256);
    error_stats rgb8 = format_error(&chain, BV_NORMAL_FORMAT_RGB8);
    error_stats rg8 = format_error(&chain, BV_NORMAL_FORMAT_RG8);
    error_stats oct8 = format_error(&chain, BV_NORMAL_FORMAT_OCT8);
    error_stats half = format_error(&chain, BV_NORMAL_FORMAT_RGB16F);
    error_stats bc5 = format_error(&chain, BV_NORMAL_FORMAT_BC5);
    printf("hemisphere, 65536 directions: rgb8 mean %.4f max %.4f | rg8 mean %.4f max %.4f | "
           "oct8 mean %.4f max %.4f | rgb16f mean %.5f max %.5f | bc5 mean %.3f max %.3f (degrees)\n",
           rgb8.mean, rgb8.max, rg8.mean, rg8.max, oct8.mean, oct8.max, half.mean, half.max,
           bc5.mean, bc5.max);
    CHECK(rgb8.max <= 0.4, "rgb8: max error %.4f degrees over 0.4", rgb8.max);
    CHECK(rg8.mean <= 0.5, "rg8: mean error %.4f degrees over 0.5", rg8.mean);
    CHECK(oct8.max <= 0.6, "oct8: max error %.4f degrees over 0.6", oct8.max);
    CHECK(half.max <= 0.05, "rgb16f: max error %.5f degrees over 0.05", half.max);
    /* Two channels rebuild z, whose error grows toward the horizon: worse at worst than rgb8. */
    CHECK(rg8.max > rgb8.max, "rg8's max %.4f should exceed rgb8's %.4f", rg8.max, rgb8.max);
    /* (BC5 is printed only: 16 scattered directions per block are its worst case, not a bound;
     * tests/formats checks the encoder.) */
    free_test_chain(&chain);
}

/* A rough map (every texel tilted 30 degrees, alternating direction) whose box-filtered bytes
 * would average to short vectors: each encoded mip level must hold unit vectors again. */
static void test_mips_renormalized(void)
{
    const int w = 64, h = 40; /* not a power of two along y: 40, 20, 10, 5, 2, 1 */
    bvi_image image = {.width = w, .height = h, .channels = 3, .pixels = malloc((size_t)w * h * 3)};
    double tilt = 30.0 * PI / 180.0;
    for (int y = 0; y < h; y++) {
        for (int x = 0; x < w; x++) {
            double sx = ((x + y) & 1) ? 1.0 : -1.0;
            float n[3] = {(float)(sx * sin(tilt)), 0.0f, (float)cos(tilt)};
            for (int c = 0; c < 3; c++) {
                image.pixels[3 * (y * w + x) + c] = (uint8_t)lrint((n[c] * 0.5 + 0.5) * 255.0);
            }
        }
    }
    bvi_normal_chain chain;
    CHECK(bvi_normal_chain_build(&image, 0, &chain, NULL) == BV_SUCCESS, "chain: %s", bv_last_error());
    CHECK(chain.level_count == 7, "64x40 has 7 levels, not %d", chain.level_count);
    int expected_h[] = {40, 20, 10, 5, 2, 1, 1};
    for (int i = 0; i < chain.level_count && i < 7; i++) {
        CHECK(chain.levels[i].height == expected_h[i] && chain.levels[i].width == (w >> i),
              "level %d is %dx%d", i, chain.levels[i].width, chain.levels[i].height);
    }
    /* Level 1 averages two +30 and two -30 texels: the mean is straight up, of length cos 30
     * (within the 8-bit rounding of the texels). */
    const bvi_normal_level *one = &chain.levels[1];
    CHECK(fabsf(one->normals[2] - 1.0f) < 1e-4f && fabsf(one->lengths[0] - (float)cos(tilt)) < 0.01f,
          "level 1: normal z %.6f, length %.4f (expected 1 and %.4f)", one->normals[2],
          one->lengths[0], cos(tilt));
    bvi_encoded_map map;
    CHECK(bvi_normal_map_encode(&image, &chain, BV_NORMAL_FORMAT_RGB8, 0, &map) == BV_SUCCESS,
          "encode: %s", bv_last_error());
    CHECK(memcmp(map.levels[0].data, image.pixels, (size_t)w * h * 3) == 0,
          "rgb8 level 0 must be the stored bytes");
    for (int i = 1; i < map.level_count; i++) {
        const bvi_encoded_level *level = &map.levels[i];
        double worst = 0.0;
        for (size_t t = 0; t < (size_t)level->width * (size_t)level->height; t++) {
            double v[3], len2 = 0.0;
            for (int c = 0; c < 3; c++) {
                v[c] = level->data[3 * t + (size_t)c] * (2.0 / 255.0) - 1.0;
                len2 += v[c] * v[c];
            }
            worst = fmax(worst, fabs(sqrt(len2) - 1.0));
        }
        /* 8-bit rounding moves each component by at most 1/255: |n| within sqrt(3)/255. */
        CHECK(worst <= sqrt(3.0) / 255.0, "rgb8 level %d: stored length off by %.4f", i, worst);
    }
    bvi_encoded_map_free(&map);
    bvi_normal_chain_free(&chain);
    free(image.pixels);
}

/* Every channel count and tiny sizes, in every format: finite unit output, no crash. */
static void test_odd_inputs(void)
{
    const int sizes[][2] = {{1, 1}, {3, 5}, {5, 3}, {7, 1}};
    for (int channels = 1; channels <= 4; channels++) {
        for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
            int w = sizes[s][0], h = sizes[s][1];
            bvi_image image = {.width = w, .height = h, .channels = channels, .pixels = malloc((size_t)w * h * (size_t)channels)};
            for (int i = 0; i < w * h * channels; i++) {
                image.pixels[i] = (uint8_t)(37 * i + 11);
            }
            bvi_normal_chain chain;
            bvi_normal_source_stats stats;
            CHECK(bvi_normal_chain_build(&image, 0, &chain, &stats) == BV_SUCCESS, "%dx%dx%d: %s",
                  w, h, channels, bv_last_error());
            CHECK(stats.grey == (channels < 3), "%dx%dx%d: grey %d", w, h, channels, stats.grey);
            for (int f = 0; f < BV_NORMAL_FORMAT_COUNT; f++) {
                if (f == BV_NORMAL_FORMAT_NONE) {
                    continue;
                }
                bvi_encoded_map map;
                CHECK(bvi_normal_map_encode(&image, &chain, (bv_normal_format)f, 0, &map) == BV_SUCCESS,
                      "%s %dx%dx%d: %s", bv_normal_format_name((bv_normal_format)f), w, h, channels,
                      bv_last_error());
                for (int i = 0; i < map.level_count; i++) {
                    const bvi_encoded_level *level = &map.levels[i];
                    size_t n = (size_t)level->width * (size_t)level->height;
                    float *decoded = malloc(n * 3 * sizeof(float));
                    bvi_normal_level_decode((bv_normal_format)f == BV_NORMAL_FORMAT_BC5_DRIVER
                                                ? BV_NORMAL_FORMAT_RG8 : (bv_normal_format)f,
                                            level, decoded);
                    for (size_t t = 0; t < n; t++) {
                        float *d = &decoded[3 * t];
                        float len = sqrtf(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                        CHECK(isfinite(len) && fabsf(len - 1.0f) < 1e-5f, "%s %dx%dx%d level %d: |n| = %g",
                              bv_normal_format_name((bv_normal_format)f), w, h, channels, i, len);
                    }
                    free(decoded);
                }
                bvi_encoded_map_free(&map);
            }
            bvi_normal_chain_free(&chain);
            free(image.pixels);
        }
    }
}

/* The renderer's direct encoder (bvi_normal_maps_encode) against the float chain and
 * bvi_normal_map_encode_from: the same bytes at every level from the first asked for, the same
 * Toksvig lengths and the same source counts, for every format, channel count, odd and even
 * sides (the 2x2 path and the general taps), one thread and two, and several first levels. */
static void check_same_map(const bvi_encoded_map *direct, const bvi_encoded_map *reference,
                           const char *what)
{
    CHECK(direct->level_count == reference->level_count && direct->first_level == reference->first_level,
          "%s: levels %d from %d, reference %d from %d", what, direct->level_count,
          direct->first_level, reference->level_count, reference->first_level);
    for (int i = reference->first_level; i < reference->level_count && i < direct->level_count; i++) {
        const bvi_encoded_level *a = &direct->levels[i], *b = &reference->levels[i];
        /* `bytes` is the size on the GPU; before upload bc5-driver data is its RG8 */
        size_t data_bytes = reference->format == BV_NORMAL_FORMAT_BC5
                                ? b->bytes
                                : (size_t)b->width * (size_t)b->height * bvi_normal_texel_bytes(reference->format);
        bool same = a->width == b->width && a->height == b->height && a->bytes == b->bytes &&
                    memcmp(a->data, b->data, data_bytes) == 0;
        CHECK(same, "%s level %d: %dx%d, %zu bytes differ from the chain's", what, i, a->width,
              a->height, a->bytes);
    }
}

static void check_same_toksvig(const bvi_encoded_map *lengths, const bvi_normal_chain *chain,
                               const char *what)
{
    for (int i = lengths->first_level; i < chain->level_count; i++) {
        const bvi_normal_level *level = &chain->levels[i];
        size_t n = (size_t)level->width * (size_t)level->height;
        size_t differ = 0;
        for (size_t t = 0; t < n; t++) {
            float length = !level->lengths ? 1.0f : level->lengths[t] < 1.0f ? level->lengths[t] : 1.0f;
            differ += lengths->levels[i].data[t] != (uint8_t)(length * 255.0f + 0.5f);
        }
        CHECK(differ == 0, "%s: Toksvig level %d: %zu of %zu lengths differ", what, i, differ, n);
    }
}

static void test_direct_matches_chain(void)
{
    const int sizes[][2] = {{1, 1}, {3, 5}, {7, 1}, {2, 64}, {64, 64}, {66, 34}, {37, 20}, {1024, 512}};
    const int first_levels[] = {0, 2, 99};
    for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
        for (int channels = 1; channels <= 4; channels++) {
            int w = sizes[s][0], h = sizes[s][1];
            size_t n = (size_t)w * (size_t)h * (size_t)channels;
            bvi_image image = {.width = w, .height = h, .channels = channels, .pixels = malloc(n)};
            uint32_t state = 12345u + (uint32_t)(w * 31 + h * 7 + channels);
            for (size_t i = 0; i < n; i++) {
                state = state * 1664525u + 1013904223u;
                /* mostly a tangent-space map, some texels anywhere (below the horizon, grey) */
                int c = (int)(i % (size_t)channels);
                uint8_t noise = (uint8_t)(state >> 24);
                image.pixels[i] = (state >> 8) % 8 == 0 ? noise : c == 2 ? (uint8_t)(200 + noise % 56)
                                                                        : (uint8_t)(96 + noise % 64);
            }
            bvi_normal_chain chain;
            bvi_normal_source_stats stats;
            CHECK(bvi_normal_chain_build(&image, 0, &chain, &stats) == BV_SUCCESS, "chain: %s",
                  bv_last_error());
            for (int f = 0; f < BV_NORMAL_FORMAT_COUNT; f++) {
                if (f == BV_NORMAL_FORMAT_NONE) {
                    continue;
                }
                for (size_t l = 0; l < sizeof first_levels / sizeof first_levels[0]; l++) {
                    int threads = (int)l % 2; /* 0: every core, 1: one */
                    bvi_normal_encode_desc desc = {
                        .formats = {(bv_normal_format)f, BV_NORMAL_FORMAT_RGB16F},
                        .format_count = f == BV_NORMAL_FORMAT_RGB16F ? 1 : 2,
                        .toksvig = true, .first_level = first_levels[l], .threads = threads};
                    bvi_normal_encoded direct;
                    char what[128];
                    snprintf(what, sizeof what, "%s %dx%dx%d from level %d, %d threads",
                             bv_normal_format_name((bv_normal_format)f), w, h, channels,
                             first_levels[l], threads);
                    if (bvi_normal_maps_encode(&image, &desc, &direct) != BV_SUCCESS) {
                        CHECK(false, "%s: %s", what, bv_last_error());
                        continue;
                    }
                    for (int k = 0; k < desc.format_count; k++) {
                        bvi_encoded_map reference;
                        CHECK(bvi_normal_map_encode_from(&image, &chain, desc.formats[k], first_levels[l],
                                                         threads, &reference) == BV_SUCCESS,
                              "%s: %s", what, bv_last_error());
                        check_same_map(&direct.maps[k], &reference, what);
                        bvi_encoded_map_free(&reference);
                    }
                    check_same_toksvig(&direct.toksvig, &chain, what);
                    CHECK(memcmp(&direct.stats, &stats, sizeof stats) == 0 ||
                          (direct.stats.texels == stats.texels && direct.stats.grey == stats.grey &&
                           direct.stats.below_horizon == stats.below_horizon &&
                           direct.stats.far_from_unit == stats.far_from_unit &&
                           direct.stats.near_grey == stats.near_grey),
                          "%s: source counts differ (below horizon %llu / %llu, off unit %llu / "
                          "%llu, near grey %llu / %llu)", what,
                          (unsigned long long)direct.stats.below_horizon,
                          (unsigned long long)stats.below_horizon,
                          (unsigned long long)direct.stats.far_from_unit,
                          (unsigned long long)stats.far_from_unit,
                          (unsigned long long)direct.stats.near_grey,
                          (unsigned long long)stats.near_grey);
                    bvi_normal_encoded_free(&direct);
                }
            }
            bvi_normal_chain_free(&chain);
            free(image.pixels);
        }
    }
}

int main(void)
{
    test_error_bounds();
    test_mips_renormalized();
    test_odd_inputs();
    test_direct_matches_chain();
    return check_exit_code();
}
