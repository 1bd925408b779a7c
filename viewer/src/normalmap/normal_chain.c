/* The float reference of a normal map: level 0 decoded from the image, each further level the
 * area-weighted mean of the level-0 unit vectors it covers, renormalized. The length of that mean
 * is kept: short means mark bumpy, minified regions (Toksvig's factor). */
#include "normal_formats.h"

#include "util/error.h"
#include "util/large_alloc.h"
#include "texture/mip_taps.h"
#include "normal_filter.h"
#include "util/parallel.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Work below this many texels is not worth a second thread. */
#define PARALLEL_TEXELS (64u * 1024u)

typedef struct decode_job {
    const bvi_image *source;
    bvi_normal_level *level;
    bvi_normal_source_stats *stats; /* one per worker */
} decode_job;

static void decode_rows(uint32_t begin, uint32_t end, int worker, void *user)
{
    const decode_job *job = user;
    const bvi_image *image = job->source;
    int channels = image->channels;
    bvi_normal_source_stats counts = {.grey = true}; /* in registers, not through a pointer */
    size_t first = (size_t)begin * (size_t)image->width, last = (size_t)end * (size_t)image->width;
    for (size_t i = first; i < last; i++) {
        const uint8_t *texel = &image->pixels[i * (size_t)channels];
        float v[3], length;
        bvi_normal_texel_vector(texel, channels, v);
        bvi_normal_store_unit(v, &job->level->normals[3 * i], &length);
        bvi_normal_stats_add(&counts, texel, channels, v, length);
    }
    bvi_normal_stats_merge(&job->stats[worker], &counts);
}

/* A level from the means of the level above, through the taps of mip_taps.h. */
typedef struct filter_job {
    const float *source_means; /* 3 floats per texel of the level above */
    int source_width;
    const bvi_axis_taps *taps_x, *taps_y;
    bvi_normal_level *level;
    float *means;
} filter_job;

static void filter_rows(uint32_t begin, uint32_t end, int worker, void *user)
{
    (void)worker;
    const filter_job *job = user;
    int width = job->level->width;
    for (uint32_t y = begin; y < end; y++) {
        const bvi_axis_taps *ty = &job->taps_y[y];
        for (int x = 0; x < width; x++) {
            const bvi_axis_taps *tx = &job->taps_x[x];
            float sum[3];
            bvi_normal_filter_texel(job->source_means, (size_t)job->source_width, tx, ty, sum);
            size_t at = (size_t)y * (size_t)width + (size_t)x;
            memcpy(&job->means[3 * at], sum, sizeof sum);
            bvi_normal_store_unit(sum, &job->level->normals[3 * at], &job->level->lengths[at]);
        }
    }
}

static int threads_for(int threads, size_t texels)
{
    return texels < PARALLEL_TEXELS ? 1 : threads;
}

static bool allocate_level(bvi_normal_level *level, int width, int height, bool with_lengths)
{
    size_t texels = (size_t)width * (size_t)height;
    level->width = width;
    level->height = height;
    level->normals = bvi_large_alloc(texels * 3 * sizeof(float));
    level->lengths = with_lengths ? bvi_large_alloc(texels * sizeof(float)) : NULL;
    return level->normals && (level->lengths || !with_lengths);
}

static bv_result decode_level0(const bvi_image *source, int threads, bvi_normal_chain *chain,
                               bvi_normal_source_stats *stats)
{
    bvi_normal_level *level = &chain->levels[0];
    if (!allocate_level(level, source->width, source->height, false)) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "normal map of %dx%d: out of memory",
                        source->width, source->height);
    }
    bvi_normal_source_stats counts[BVI_PARALLEL_MAX_THREADS];
    for (int i = 0; i < BVI_PARALLEL_MAX_THREADS; i++) {
        counts[i] = (bvi_normal_source_stats){.grey = true};
    }
    decode_job job = {source, level, counts};
    bvi_parallel_for((uint32_t)source->height,
                     threads_for(threads, (size_t)source->width * (size_t)source->height),
                     decode_rows, &job);
    bvi_normal_source_stats total = {.texels = (uint64_t)source->width * (uint64_t)source->height,
                                     .grey = true};
    for (int i = 0; i < BVI_PARALLEL_MAX_THREADS; i++) {
        bvi_normal_stats_merge(&total, &counts[i]);
    }
    if (stats) {
        *stats = total;
    }
    return BV_SUCCESS;
}

/* Level `index` from the means of the level above (level 0's means are its unit vectors). */
static bv_result filter_level(bvi_normal_chain *chain, int index, const float *source_means,
                              float *means, int threads)
{
    const bvi_normal_level *above = &chain->levels[index - 1];
    int width = bvi_mip_next_size(above->width);
    int height = bvi_mip_next_size(above->height);
    bvi_normal_level *level = &chain->levels[index];
    bvi_axis_taps *taps_x = bvi_large_alloc((size_t)(width + height) * sizeof *taps_x);
    if (!allocate_level(level, width, height, true) || !taps_x) {
        bvi_large_free(taps_x);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "normal map mip level %d: out of memory", index);
    }
    bvi_axis_taps *taps_y = taps_x + width;
    bvi_mip_taps(above->width, width, taps_x);
    bvi_mip_taps(above->height, height, taps_y);
    filter_job job = {source_means, above->width, taps_x, taps_y, level, means};
    bvi_parallel_for((uint32_t)height, threads_for(threads, (size_t)width * (size_t)height),
                     filter_rows, &job);
    bvi_large_free(taps_x);
    return BV_SUCCESS;
}

static bv_result build_chain(const bvi_image *source, int threads, int max_levels,
                             bvi_normal_chain *out, bvi_normal_source_stats *stats)
{
    *out = (bvi_normal_chain){0};
    if (!source->pixels || source->width < 1 || source->height < 1 || source->channels < 1 ||
        source->channels > 4) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "normal map: no pixels, or %d channels",
                        source->channels);
    }
    int levels = bvi_mip_level_count(source->width, source->height);
    if (levels > BVI_MAX_MIP_LEVELS) {
        return bvi_fail(BV_ERROR_UNSUPPORTED, "normal map of %dx%d: over %d mip levels",
                        source->width, source->height, BVI_MAX_MIP_LEVELS);
    }
    out->level_count = 1;
    bv_result result = decode_level0(source, threads, out, stats);
    levels = levels < max_levels ? levels : max_levels;
    /* Means of the level being made and of the one above; level 1 is the biggest needed. */
    size_t scratch_texels = (size_t)(source->width / 2 + 1) * (size_t)(source->height / 2 + 1);
    float *means[2] = {NULL, NULL};
    if (result == BV_SUCCESS && levels > 1) {
        means[0] = bvi_large_alloc(scratch_texels * 3 * sizeof(float));
        means[1] = bvi_large_alloc(scratch_texels * 3 * sizeof(float));
        if (!means[0] || !means[1]) {
            result = bvi_fail(BV_ERROR_OUT_OF_MEMORY, "normal map mip chain: out of memory");
        }
    }
    const float *above = out->levels[0].normals;
    for (int i = 1; i < levels && result == BV_SUCCESS; i++) {
        float *here = means[i & 1];
        result = filter_level(out, i, above, here, threads);
        out->level_count = i + 1;
        above = here;
    }
    bvi_large_free(means[0]);
    bvi_large_free(means[1]);
    if (result != BV_SUCCESS) {
        bvi_normal_chain_free(out);
    }
    return result;
}

bv_result bvi_normal_chain_build(const bvi_image *source, int threads, bvi_normal_chain *out,
                                 bvi_normal_source_stats *stats)
{
    return build_chain(source, threads, BVI_MAX_MIP_LEVELS, out, stats);
}

bv_result bvi_normal_chain_build_levels(const bvi_image *source, int threads, int max_levels,
                                        bvi_normal_chain *out, bvi_normal_source_stats *stats)
{
    return build_chain(source, threads, max_levels < 1 ? 1 : max_levels, out, stats);
}

void bvi_normal_chain_free(bvi_normal_chain *chain)
{
    for (int i = 0; i < chain->level_count; i++) {
        bvi_large_free(chain->levels[i].normals);
        bvi_large_free(chain->levels[i].lengths);
    }
    *chain = (bvi_normal_chain){0};
}
