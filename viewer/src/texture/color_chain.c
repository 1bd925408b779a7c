/* Colour mip chains on the CPU (color_chain.h). Level 1 is filtered straight from the 8-bit
 * source through a table; every later level from the float means of the level above. */
#include "color_chain.h"

#include "util/error.h"
#include "util/large_alloc.h"
#include "util/parallel.h"

#include <math.h>
#include <pthread.h>
#include <string.h>

/* Work below this many texels is not worth a second thread. */
#define PARALLEL_TEXELS (64u * 1024u)

static float to_float[2][256];    /* [srgb][byte]: the value in linear light */
static float srgb_threshold[256]; /* the linear value halfway (in sRGB code) between codes i, i+1;
                                   * the last is above every value */
/* The sRGB code of linear i / SRGB_STEPS rounded down, where encoding starts its search. */
#define SRGB_STEPS 65536
static uint8_t srgb_start[SRGB_STEPS + 1];
static pthread_once_t tables_once = PTHREAD_ONCE_INIT;

static double srgb_decode(double c)
{
    return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}

static void make_tables(void)
{
    for (int i = 0; i < 256; i++) {
        to_float[0][i] = (float)i / 255.0f;
        to_float[1][i] = (float)srgb_decode(i / 255.0);
    }
    for (int i = 0; i < 255; i++) {
        srgb_threshold[i] = (float)srgb_decode((i + 0.5) / 255.0);
    }
    srgb_threshold[255] = INFINITY;
    int code = 0;
    for (int i = 0; i <= SRGB_STEPS; i++) {
        while ((float)i / SRGB_STEPS > srgb_threshold[code]) {
            code++;
        }
        srgb_start[i] = (uint8_t)code;
    }
}

/* The sRGB code nearest in code space, which is the count of thresholds below the value: from
 * the table's code for the value rounded down, a step or two up (two codes are at least 1/65536
 * apart in linear light except near 0, where the table's steps are finer than the codes). */
static uint8_t encode_srgb(float linear)
{
    if (!(linear > 0.0f)) {
        return 0;
    }
    if (linear >= 1.0f) {
        return 255;
    }
    int code = srgb_start[(int)(linear * SRGB_STEPS)];
    while (linear > srgb_threshold[code]) {
        code++;
    }
    return (uint8_t)code;
}

static uint8_t encode_linear(float value)
{
    float scaled = value * 255.0f + 0.5f;
    return scaled <= 0.0f ? 0 : scaled >= 255.0f ? 255 : (uint8_t)scaled;
}

typedef struct filter_job {
    const uint8_t *source_bytes; /* level 0, or NULL and then... */
    const float *source_means;   /* ...the float means of the level above */
    int source_width, channels;
    bool srgb;
    const bvi_axis_taps *taps_x, *taps_y;
    int width;
    float *means;   /* this level's float means, for the next; NULL at the last level */
    uint8_t *bytes; /* this level encoded, or NULL when it is above first_level */
} filter_job;

static float source_value(const filter_job *job, size_t texel, int c)
{
    size_t at = texel * (size_t)job->channels + (size_t)c;
    if (job->source_bytes) {
        return to_float[job->srgb && c < 3][job->source_bytes[at]];
    }
    return job->source_means[at];
}

static void store_texel(const filter_job *job, size_t at, const float *sum)
{
    if (job->means) {
        memcpy(&job->means[at], sum, (size_t)job->channels * sizeof(float));
    }
    if (job->bytes) {
        for (int c = 0; c < job->channels; c++) {
            job->bytes[at + (size_t)c] = job->srgb && c < 3 ? encode_srgb(sum[c]) : encode_linear(sum[c]);
        }
    }
}

/* Even sides, the usual case: each texel is the plain mean of a 2x2 block, the same weights the
 * general taps give, summed in the same order, without their bookkeeping. `channels` and `srgb`
 * are constants in each caller below, so that each combination compiles to its own loop. */
static inline __attribute__((always_inline)) void box_rows_of(const filter_job *job, uint32_t begin,
                                                              uint32_t end, const int channels,
                                                              const bool srgb)
{
    size_t source_stride = (size_t)job->source_width * (size_t)channels;
    const size_t step = (size_t)channels;
    for (uint32_t y = begin; y < end; y++) {
        size_t top = (size_t)(2 * y) * source_stride, bottom = top + source_stride;
        size_t out = (size_t)y * (size_t)job->width * step;
        for (int x = 0; x < job->width; x++, out += step) {
            float sum[4];
            size_t left = (size_t)(2 * x) * step;
            for (int c = 0; c < channels; c++) {
                size_t a = top + left + (size_t)c, b = bottom + left + (size_t)c;
                float v00, v01, v10, v11;
                if (job->source_bytes) {
                    const float *table = to_float[srgb && c < 3];
                    const uint8_t *s = job->source_bytes;
                    v00 = table[s[a]], v01 = table[s[a + step]];
                    v10 = table[s[b]], v11 = table[s[b + step]];
                } else {
                    const float *s = job->source_means;
                    v00 = s[a], v01 = s[a + step], v10 = s[b], v11 = s[b + step];
                }
                sum[c] = 0.25f * v00 + 0.25f * v01 + 0.25f * v10 + 0.25f * v11;
            }
            if (job->means) {
                for (int c = 0; c < channels; c++) {
                    job->means[out + (size_t)c] = sum[c];
                }
            }
            if (job->bytes) {
                for (int c = 0; c < channels; c++) {
                    job->bytes[out + (size_t)c] = srgb && c < 3 ? encode_srgb(sum[c]) : encode_linear(sum[c]);
                }
            }
        }
    }
}

static void box_rows(uint32_t begin, uint32_t end, int worker, void *user)
{
    (void)worker;
    const filter_job *job = user;
    switch (job->channels * 2 + job->srgb) {
    case 2: box_rows_of(job, begin, end, 1, false); break;
    case 3: box_rows_of(job, begin, end, 1, true); break;
    case 4: box_rows_of(job, begin, end, 2, false); break;
    case 5: box_rows_of(job, begin, end, 2, true); break;
    case 6: box_rows_of(job, begin, end, 3, false); break;
    case 7: box_rows_of(job, begin, end, 3, true); break;
    case 8: box_rows_of(job, begin, end, 4, false); break;
    default: box_rows_of(job, begin, end, 4, true); break;
    }
}

static void filter_rows(uint32_t begin, uint32_t end, int worker, void *user)
{
    (void)worker;
    const filter_job *job = user;
    int channels = job->channels;
    for (uint32_t y = begin; y < end; y++) {
        const bvi_axis_taps *ty = &job->taps_y[y];
        for (int x = 0; x < job->width; x++) {
            const bvi_axis_taps *tx = &job->taps_x[x];
            float sum[4] = {0.0f, 0.0f, 0.0f, 0.0f};
            for (int j = 0; j < ty->count; j++) {
                size_t row = (size_t)(ty->first + (uint32_t)j) * (size_t)job->source_width;
                for (int i = 0; i < tx->count; i++) {
                    float w = ty->weight[j] * tx->weight[i];
                    size_t texel = row + tx->first + (uint32_t)i;
                    for (int c = 0; c < channels; c++) {
                        sum[c] += w * source_value(job, texel, c);
                    }
                }
            }
            store_texel(job, ((size_t)y * (size_t)job->width + (size_t)x) * (size_t)channels, sum);
        }
    }
}

void bvi_color_chain_free(bvi_color_chain *chain)
{
    for (int i = 0; i < BVI_MAX_MIP_LEVELS; i++) {
        bvi_large_free(chain->owned[i]);
    }
    *chain = (bvi_color_chain){0};
}

/* What making a chain's levels shares: the float means of two levels, the one being made and
 * the one above (odd levels in means[1], level 1 the largest; even ones in means[0], level 2 the
 * largest; the last level keeps none), and the filter taps of one level. */
typedef struct chain_scratch {
    float *means[2];
    bvi_axis_taps *taps;
    const float *above; /* the means of the level above the one being made */
} chain_scratch;

static bv_result alloc_scratch(const bvi_image *source, int levels, chain_scratch *scratch)
{
    int width1 = bvi_mip_next_size(source->width), height1 = bvi_mip_next_size(source->height);
    size_t level1 = (size_t)width1 * (size_t)height1 * (size_t)source->channels;
    size_t level2 = (size_t)bvi_mip_next_size(width1) * (size_t)bvi_mip_next_size(height1) *
                    (size_t)source->channels;
    *scratch = (chain_scratch){
        .means = {levels > 3 ? bvi_large_alloc(level2 * sizeof(float)) : NULL,
                  levels > 2 ? bvi_large_alloc(level1 * sizeof(float)) : NULL},
        .taps = bvi_large_alloc((size_t)(source->width + source->height) * sizeof *scratch->taps),
    };
    if (!scratch->taps || (levels > 3 && !scratch->means[0]) || (levels > 2 && !scratch->means[1])) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "mip chain of a %dx%d texture: out of memory",
                        source->width, source->height);
    }
    return BV_SUCCESS;
}

static void free_scratch(chain_scratch *scratch)
{
    bvi_large_free(scratch->taps);
    bvi_large_free(scratch->means[0]);
    bvi_large_free(scratch->means[1]);
}

/* Level i from level i - 1: from the source's bytes for level 1, from the means above after;
 * its bytes are kept only from the first level on. */
static bv_result make_level(const bvi_image *source, bool srgb, int i, chain_scratch *scratch,
                            bvi_color_chain *out)
{
    const bvi_color_level *previous = &out->levels[i - 1];
    int width = bvi_mip_next_size(previous->width);
    int height = bvi_mip_next_size(previous->height);
    uint8_t *bytes = NULL;
    if (i >= out->first_level) {
        bytes = bvi_large_alloc((size_t)width * (size_t)height * (size_t)source->channels);
        if (!bytes) {
            return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "mip level %d: out of memory", i);
        }
        out->owned[i] = bytes;
    }
    bvi_axis_taps *taps_x = scratch->taps, *taps_y = scratch->taps + width;
    bvi_mip_taps(previous->width, width, taps_x);
    bvi_mip_taps(previous->height, height, taps_y);
    filter_job job = {
        .source_bytes = i == 1 ? source->pixels : NULL,
        .source_means = scratch->above,
        .source_width = previous->width,
        .channels = source->channels,
        .srgb = srgb,
        .taps_x = taps_x,
        .taps_y = taps_y,
        .width = width,
        .means = i + 1 < out->level_count ? scratch->means[i & 1] : NULL,
        .bytes = bytes,
    };
    size_t texels = (size_t)width * (size_t)height;
    bool box = previous->width == 2 * width && previous->height == 2 * height;
    bvi_parallel_for((uint32_t)height, texels < PARALLEL_TEXELS ? 1 : 0,
                     box ? box_rows : filter_rows, &job);
    out->levels[i] = (bvi_color_level){width, height, bytes};
    scratch->above = job.means;
    return BV_SUCCESS;
}

bv_result bvi_color_chain_build(const bvi_image *source, bool srgb, int first_level,
                                bvi_color_chain *out)
{
    *out = (bvi_color_chain){.channels = source->channels};
    if (!source->pixels || source->width < 1 || source->height < 1 || source->channels < 1 ||
        source->channels > 4) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "colour texture: no pixels, or %d channels",
                        source->channels);
    }
    int levels = bvi_mip_level_count(source->width, source->height);
    if (levels > BVI_MAX_MIP_LEVELS) {
        return bvi_fail(BV_ERROR_UNSUPPORTED, "texture of %dx%d: over %d mip levels",
                        source->width, source->height, BVI_MAX_MIP_LEVELS);
    }
    pthread_once(&tables_once, make_tables);
    out->level_count = levels;
    out->first_level = first_level < 0 ? 0 : first_level >= levels ? levels - 1 : first_level;
    out->levels[0] = (bvi_color_level){source->width, source->height,
                                       out->first_level == 0 ? source->pixels : NULL};
    chain_scratch scratch;
    bv_result result = alloc_scratch(source, levels, &scratch);
    for (int i = 1; i < levels && result == BV_SUCCESS; i++) {
        result = make_level(source, srgb, i, &scratch, out);
    }
    free_scratch(&scratch);
    if (result != BV_SUCCESS) {
        bvi_color_chain_free(out);
    }
    return result;
}
