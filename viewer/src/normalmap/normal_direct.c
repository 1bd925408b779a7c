/* A normal map's textures straight from its 8-bit texels (normal_formats.h). The float chain
 * holds every level as unit vectors (level 0 alone is 12 bytes a texel: 48 MiB for 2048x2048),
 * and fresh memory is what a screenshot pays most for; here a level exists only as the means it
 * hands to the next level and as the bytes it is encoded to, row by row. */
#include "normal_formats.h"

#include "bc5.h"
#include "util/error.h"
#include "util/large_alloc.h"
#include "normal_filter.h"
#include "util/parallel.h"

#include <string.h>

/* Work below this many texels is not worth a second thread. */
#define PARALLEL_TEXELS (64u * 1024u)
/* A worker's scratch, in floats per texel of a source row: a row's unit vectors and lengths
 * (4), and for level 1, two source rows' unit vectors and lengths apart (8). */
#define SCRATCH_PER_TEXEL 12

typedef struct level_job {
    const bvi_image *source;  /* level 1 is filtered from its bytes, and level 0 copied */
    const float *above;       /* later levels: the means of the level above */
    int above_width;
    const bvi_axis_taps *taps_x, *taps_y;
    int width, height;
    float *means;             /* this level's, for the next; NULL at the last */
    const bvi_normal_encode_desc *desc;
    uint8_t *out[BVI_NORMAL_MAX_OUTPUTS]; /* this level's texels per format; NULL: left out */
    uint8_t *toksvig;
    float *scratch;           /* per worker SCRATCH_PER_TEXEL floats per source texel of a row */
    bvi_normal_source_stats *stats; /* per worker, counted over the source rows (level 1) */
} level_job;

static int threads_for(int threads, size_t texels)
{
    return texels < PARALLEL_TEXELS ? 1 : threads;
}

/* The filter of normal_filter.h with level 0's unit vectors made from the bytes as it goes. */
static void filter_bytes(const bvi_image *source, const bvi_axis_taps *tx,
                         const bvi_axis_taps *ty, float sum[3])
{
    int channels = source->channels;
    size_t stride = (size_t)source->width * (size_t)channels;
    sum[0] = sum[1] = sum[2] = 0.0f;
    for (int j = 0; j < ty->count; j++) {
        const uint8_t *row = &source->pixels[(size_t)(ty->first + (uint32_t)j) * stride];
        for (int i = 0; i < tx->count; i++) {
            float v[3], m[3], length;
            bvi_normal_texel_vector(&row[(tx->first + (uint32_t)i) * (size_t)channels], channels, v);
            bvi_normal_store_unit(v, m, &length);
            float w = ty->weight[j] * tx->weight[i];
            sum[0] += w * m[0];
            sum[1] += w * m[1];
            sum[2] += w * m[2];
        }
    }
}

/* Source rows [begin, end) into `stats`. */
static void count_rows(const bvi_image *source, uint32_t begin, uint32_t end,
                       bvi_normal_source_stats *stats)
{
    int channels = source->channels;
    size_t first = (size_t)begin * (size_t)source->width, last = (size_t)end * (size_t)source->width;
    for (size_t i = first; i < last; i++) {
        const uint8_t *texel = &source->pixels[i * (size_t)channels];
        float v[3];
        bvi_normal_texel_vector(texel, channels, v);
        float length = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); /* as store_unit has it */
        bvi_normal_stats_add(stats, texel, channels, v, length);
    }
}

static void emit_row(const level_job *job, uint32_t y, const float *normals, const float *lengths)
{
    size_t width = (size_t)job->width, first = (size_t)y * width;
    for (int f = 0; f < job->desc->format_count; f++) {
        if (job->out[f]) {
            bv_normal_format format = job->desc->formats[f];
            bvi_normal_encode_texels(format, normals, width,
                                     &job->out[f][first * bvi_normal_texel_bytes(format)]);
        }
    }
    if (job->toksvig) {
        for (size_t x = 0; x < width; x++) {
            float length = lengths[x] < 1.0f ? lengths[x] : 1.0f;
            job->toksvig[first + x] = (uint8_t)(length * 255.0f + 0.5f);
        }
    }
}

#if !defined(__SSE2__)
/* Level 1 of a level 0 with even sides: each texel the mean of a 2x2 block, in the order and with
 * the weights (1/2 x 1/2) of the general filter, so the same bits; counting each source texel
 * once, in registers. */
static void box_row_from_bytes(const level_job *job, uint32_t y, float *normals, float *lengths,
                               bvi_normal_source_stats *stats)
{
    const bvi_image *source = job->source;
    int channels = source->channels;
    size_t stride = (size_t)source->width * (size_t)channels;
    const uint8_t *rows[2] = {&source->pixels[(size_t)(2 * y) * stride],
                              &source->pixels[(size_t)(2 * y + 1) * stride]};
    const float w = 0.5f * 0.5f;
    bvi_normal_source_stats counts = {.grey = true};
    for (int x = 0; x < job->width; x++) {
        float sum[3] = {0.0f, 0.0f, 0.0f};
        for (int j = 0; j < 2; j++) {
            for (int i = 0; i < 2; i++) {
                const uint8_t *texel = &rows[j][(size_t)(2 * x + i) * (size_t)channels];
                float v[3], m[3], length;
                bvi_normal_texel_vector(texel, channels, v);
                bvi_normal_store_unit(v, m, &length);
                bvi_normal_stats_add(&counts, texel, channels, v, length);
                sum[0] += w * m[0];
                sum[1] += w * m[1];
                sum[2] += w * m[2];
            }
        }
        if (job->means) {
            memcpy(&job->means[3 * ((size_t)y * (size_t)job->width + (size_t)x)], sum, sizeof sum);
        }
        bvi_normal_store_unit(sum, &normals[3 * x], &lengths[x]);
    }
    if (stats) {
        bvi_normal_stats_merge(stats, &counts);
    }
}
#endif

#if defined(__SSE2__)
#include <emmintrin.h>

/* bvi_normal_store_unit on four vectors at once; SSE2's sqrt, division and compare round as the
 * scalar ones do, so the bits are the same. */
static inline void store_unit4(__m128 x, __m128 y, __m128 z, __m128 *ux, __m128 *uy, __m128 *uz,
                               __m128 *length)
{
    const __m128 one = _mm_set1_ps(1.0f);
    __m128 len = _mm_sqrt_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(x, x), _mm_mul_ps(y, y)), _mm_mul_ps(z, z)));
    __m128 has_direction = _mm_cmpgt_ps(len, _mm_set1_ps(1e-12f));
    __m128 inverse = _mm_div_ps(one, len);
    *ux = _mm_and_ps(has_direction, _mm_mul_ps(x, inverse));
    *uy = _mm_and_ps(has_direction, _mm_mul_ps(y, inverse));
    *uz = _mm_or_ps(_mm_and_ps(has_direction, _mm_mul_ps(z, inverse)), _mm_andnot_ps(has_direction, one));
    *length = len;
}

/* One source row's unit vectors (apart: x, y, z) and lengths, counting its texels into `stats`. */
static void unit_row4(const uint8_t *row, int channels, int width, float *ux, float *uy,
                      float *uz, float *lengths, bvi_normal_source_stats *stats)
{
    const __m128 to_signed = _mm_set1_ps(2.0f / 255.0f), one = _mm_set1_ps(1.0f);
    const __m128 abs_mask = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
    int x = 0;
    for (; x + 4 <= width; x += 4) {
        float bytes[3][4];
        for (int k = 0; k < 4; k++) {
            const uint8_t *texel = &row[(size_t)(x + k) * (size_t)channels];
            for (int c = 0; c < 3; c++) {
                bytes[c][k] = (float)texel[channels >= 3 ? c : 0];
            }
            stats->grey = stats->grey && (channels < 3 || (texel[0] == texel[1] && texel[1] == texel[2]));
            stats->near_grey += channels < 3 || (abs(texel[0] - texel[1]) <= BVI_NEAR_GREY &&
                                                 abs(texel[1] - texel[2]) <= BVI_NEAR_GREY &&
                                                 abs(texel[0] - texel[2]) <= BVI_NEAR_GREY);
        }
        __m128 vx = _mm_sub_ps(_mm_mul_ps(_mm_loadu_ps(bytes[0]), to_signed), one);
        __m128 vy = _mm_sub_ps(_mm_mul_ps(_mm_loadu_ps(bytes[1]), to_signed), one);
        __m128 vz = _mm_sub_ps(_mm_mul_ps(_mm_loadu_ps(bytes[2]), to_signed), one);
        __m128 nx, ny, nz, len;
        store_unit4(vx, vy, vz, &nx, &ny, &nz, &len);
        _mm_storeu_ps(&ux[x], nx);
        _mm_storeu_ps(&uy[x], ny);
        _mm_storeu_ps(&uz[x], nz);
        _mm_storeu_ps(&lengths[x], len);
        int below = _mm_movemask_ps(_mm_cmplt_ps(vz, _mm_setzero_ps()));
        int off_unit = _mm_movemask_ps(_mm_cmpgt_ps(_mm_and_ps(_mm_sub_ps(len, one), abs_mask),
                                                    _mm_set1_ps(0.1f)));
        /* bits set in a 4-bit mask, without a libgcc call where the CPU baseline lacks popcnt */
        static const uint8_t bit_count[16] = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};
        stats->below_horizon += bit_count[below];
        stats->far_from_unit += bit_count[off_unit];
    }
    for (; x < width; x++) {
        const uint8_t *texel = &row[(size_t)x * (size_t)channels];
        float v[3], n[3];
        bvi_normal_texel_vector(texel, channels, v);
        bvi_normal_store_unit(v, n, &lengths[x]);
        ux[x] = n[0], uy[x] = n[1], uz[x] = n[2];
        bvi_normal_stats_add(stats, texel, channels, v, lengths[x]);
    }
}

/* box_row_from_bytes four texels at a time: the two source rows' unit vectors made apart, then
 * each 2x2 mean summed in the scalar order (row 0 even, odd, row 1 even, odd). */
static void box_row_from_bytes4(const level_job *job, uint32_t y, float *normals,
                                float *lengths, bvi_normal_source_stats *stats)
{
    const bvi_image *source = job->source;
    int channels = source->channels, width = job->width, source_width = source->width;
    size_t stride = (size_t)source_width * (size_t)channels;
    float *rows = lengths + width; /* after this row's lengths: 2 rows x (x, y, z, length) */
    float *u[2][4];
    bvi_normal_source_stats counts = {.grey = true};
    for (int r = 0; r < 2; r++) {
        for (int c = 0; c < 4; c++) {
            u[r][c] = &rows[(size_t)(4 * r + c) * (size_t)source_width];
        }
        unit_row4(&source->pixels[(size_t)(2 * y + (uint32_t)r) * stride], channels, source_width,
                  u[r][0], u[r][1], u[r][2], u[r][3], &counts);
    }
    const __m128 w = _mm_set1_ps(0.5f * 0.5f);
    int x = 0;
    for (; x + 4 <= width; x += 4) {
        __m128 sum[3];
        for (int c = 0; c < 3; c++) {
            __m128 acc = _mm_setzero_ps();
            for (int r = 0; r < 2; r++) {
                __m128 a = _mm_loadu_ps(&u[r][c][2 * x]), b = _mm_loadu_ps(&u[r][c][2 * x + 4]);
                acc = _mm_add_ps(acc, _mm_mul_ps(w, _mm_shuffle_ps(a, b, _MM_SHUFFLE(2, 0, 2, 0))));
                acc = _mm_add_ps(acc, _mm_mul_ps(w, _mm_shuffle_ps(a, b, _MM_SHUFFLE(3, 1, 3, 1))));
            }
            sum[c] = acc;
        }
        __m128 n[3], len;
        store_unit4(sum[0], sum[1], sum[2], &n[0], &n[1], &n[2], &len);
        float sums[3][4], units[3][4];
        for (int c = 0; c < 3; c++) {
            _mm_storeu_ps(sums[c], sum[c]);
            _mm_storeu_ps(units[c], n[c]);
        }
        _mm_storeu_ps(&lengths[x], len);
        for (int k = 0; k < 4; k++) {
            for (int c = 0; c < 3; c++) {
                normals[3 * (x + k) + c] = units[c][k];
            }
            if (job->means) {
                float *mean = &job->means[3 * ((size_t)y * (size_t)width + (size_t)(x + k))];
                mean[0] = sums[0][k], mean[1] = sums[1][k], mean[2] = sums[2][k];
            }
        }
    }
    for (; x < width; x++) {
        float sum[3] = {0.0f, 0.0f, 0.0f};
        for (int r = 0; r < 2; r++) {
            for (int i = 0; i < 2; i++) {
                for (int c = 0; c < 3; c++) {
                    sum[c] += 0.5f * 0.5f * u[r][c][2 * x + i];
                }
            }
        }
        if (job->means) {
            memcpy(&job->means[3 * ((size_t)y * (size_t)width + (size_t)x)], sum, sizeof sum);
        }
        bvi_normal_store_unit(sum, &normals[3 * x], &lengths[x]);
    }
    if (stats) {
        bvi_normal_stats_merge(stats, &counts);
    }
}
#endif

static void level_rows(uint32_t begin, uint32_t end, int worker, void *user)
{
    const level_job *job = user;
    int width = job->width;
    float *normals = &job->scratch[(size_t)worker * SCRATCH_PER_TEXEL * (size_t)job->above_width];
    float *lengths = normals + 3 * (size_t)width;
    /* Where the level halves exactly, the filter reads each source texel once and counts it. */
    bool box = job->source && job->above_width == 2 * width && job->source->height == 2 * job->height;
    bvi_normal_source_stats *stats = job->stats ? &job->stats[worker] : NULL;
    for (uint32_t y = begin; y < end; y++) {
        if (box) {
#if defined(__SSE2__)
            box_row_from_bytes4(job, y, normals, lengths, stats);
#else
            box_row_from_bytes(job, y, normals, lengths, stats);
#endif
            emit_row(job, y, normals, lengths);
            continue;
        }
        const bvi_axis_taps *ty = &job->taps_y[y];
        for (int x = 0; x < width; x++) {
            const bvi_axis_taps *tx = &job->taps_x[x];
            float sum[3];
            if (job->above) {
                bvi_normal_filter_texel(job->above, (size_t)job->above_width, tx, ty, sum);
            } else {
                filter_bytes(job->source, tx, ty, sum);
            }
            if (job->means) {
                memcpy(&job->means[3 * ((size_t)y * (size_t)width + (size_t)x)], sum, sizeof sum);
            }
            bvi_normal_store_unit(sum, &normals[3 * x], &lengths[x]);
        }
        emit_row(job, y, normals, lengths);
    }
    if (stats && !box) {
        /* The source rows from this slice's first row's to the next slice's: each once. */
        uint32_t last = end < (uint32_t)job->height ? job->taps_y[end].first : (uint32_t)job->source->height;
        count_rows(job->source, job->taps_y[begin].first, last, stats);
    }
}

/* Level 0: the stored bytes where the format keeps them, else unit vectors made from them. */
static void level0_rows(uint32_t begin, uint32_t end, int worker, void *user)
{
    const level_job *job = user;
    const bvi_image *source = job->source;
    size_t width = (size_t)source->width;
    float *normals = &job->scratch[(size_t)worker * SCRATCH_PER_TEXEL * width];
    for (uint32_t y = begin; y < end; y++) {
        size_t first = (size_t)y * width;
        for (int f = 0; f < job->desc->format_count; f++) {
            if (!job->out[f]) {
                continue; /* the image's own bytes */
            }
            bv_normal_format format = job->desc->formats[f];
            size_t bytes = bvi_normal_texel_bytes(format);
            uint8_t *out = &job->out[f][first * bytes];
            if (bvi_normal_keeps_bytes(format)) {
                bvi_normal_copy_stored(source, first, width, (int)bytes, out);
                continue;
            }
            for (size_t x = 0; x < width; x++) {
                float v[3], length;
                bvi_normal_texel_vector(&source->pixels[(first + x) * (size_t)source->channels],
                                        source->channels, v);
                bvi_normal_store_unit(v, &normals[3 * x], &length);
            }
            bvi_normal_encode_texels(format, normals, width, out);
        }
        if (job->toksvig) {
            memset(&job->toksvig[first], 255, width); /* level 0's lengths are all 1 */
        }
    }
    if (job->stats) {
        count_rows(source, begin, end, &job->stats[worker]);
    }
}

/* The level's output buffers, or NULL ones above the first level. */
static bv_result allocate_outputs(const bvi_image *image, const bvi_normal_encode_desc *desc,
                                  int level, int width, int height, bvi_normal_encoded *out,
                                  level_job *job)
{
    size_t texels = (size_t)width * (size_t)height;
    for (int f = 0; f < desc->format_count; f++) {
        bvi_encoded_level *encoded = &out->maps[f].levels[level];
        *encoded = (bvi_encoded_level){.width = width, .height = height};
        out->maps[f].level_count = level + 1;
        job->out[f] = NULL;
        if (level < out->maps[f].first_level) {
            continue;
        }
        /* RGB8 of an RGB image: level 0 is the image's own bytes, uploaded from there. */
        if (level == 0 && desc->formats[f] == BV_NORMAL_FORMAT_RGB8 && image->channels == 3) {
            *encoded = (bvi_encoded_level){.width = width, .height = height,
                                           .data = image->pixels, .bytes = texels * 3,
                                           .borrowed = true};
            continue;
        }
        job->out[f] = bvi_large_alloc(texels * bvi_normal_texel_bytes(desc->formats[f]));
        if (!job->out[f]) {
            return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "normal map level %d: out of memory", level);
        }
        encoded->data = job->out[f];
        encoded->bytes = bvi_normal_level_gpu_bytes(desc->formats[f], width, height);
    }
    bvi_encoded_level *lengths = &out->toksvig.levels[level];
    *lengths = (bvi_encoded_level){.width = width, .height = height};
    job->toksvig = NULL;
    if (desc->toksvig) {
        out->toksvig.level_count = level + 1;
        if (level >= out->toksvig.first_level) {
            job->toksvig = bvi_large_alloc(texels);
            if (!job->toksvig) {
                return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "Toksvig level %d: out of memory", level);
            }
            *lengths = (bvi_encoded_level){.width = width, .height = height,
                                           .data = job->toksvig, .bytes = texels};
        }
    }
    return BV_SUCCESS;
}

/* BC5 levels are made as RG8 rows, then compressed whole. */
static bv_result compress_level(const bvi_normal_encode_desc *desc, int level,
                                bvi_normal_encoded *out)
{
    for (int f = 0; f < desc->format_count; f++) {
        bvi_encoded_level *encoded = &out->maps[f].levels[level];
        if (desc->formats[f] != BV_NORMAL_FORMAT_BC5 || !encoded->data) {
            continue;
        }
        uint8_t *blocks = bvi_large_alloc(encoded->bytes);
        if (!blocks) {
            return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "BC5 level %d: out of memory", level);
        }
        bvi_bc5_encode_image(encoded->data, (uint32_t)encoded->width, (uint32_t)encoded->height,
                             2, blocks, desc->threads);
        bvi_large_free(encoded->data);
        encoded->data = blocks;
    }
    return BV_SUCCESS;
}

static bv_result check_request(const bvi_image *source, const bvi_normal_encode_desc *desc)
{
    if (!source->pixels || source->width < 1 || source->height < 1 || source->channels < 1 ||
        source->channels > 4) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "normal map: no pixels, or %d channels",
                        source->channels);
    }
    if (bvi_mip_level_count(source->width, source->height) > BVI_MAX_MIP_LEVELS) {
        return bvi_fail(BV_ERROR_UNSUPPORTED, "normal map of %dx%d: over %d mip levels",
                        source->width, source->height, BVI_MAX_MIP_LEVELS);
    }
    if (desc->format_count < 0 || desc->format_count > BVI_NORMAL_MAX_OUTPUTS) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "normal map: %d formats asked for",
                        desc->format_count);
    }
    for (int f = 0; f < desc->format_count; f++) {
        if (!bvi_normal_level_gpu_bytes(desc->formats[f], 1, 1)) {
            return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "normal format %d cannot be encoded",
                            (int)desc->formats[f]);
        }
    }
    return BV_SUCCESS;
}

static bv_result encode_levels(const bvi_image *source, const bvi_normal_encode_desc *desc,
                               int levels, float *means[2], bvi_axis_taps *taps, float *scratch,
                               bvi_normal_encoded *out)
{
    bvi_normal_source_stats counts[BVI_PARALLEL_MAX_THREADS];
    for (int i = 0; i < BVI_PARALLEL_MAX_THREADS; i++) {
        counts[i] = (bvi_normal_source_stats){.grey = true};
    }
    int first = out->toksvig.first_level;
    bv_result result = BV_SUCCESS;
    int width = source->width, height = source->height;
    {
        /* Level 0 also counts the source when there is no level 1 to do it. */
        level_job job = {.source = source, .width = width, .height = height, .desc = desc,
                         .scratch = scratch, .stats = levels == 1 ? counts : NULL};
        result = allocate_outputs(source, desc, 0, width, height, out, &job);
        if (result == BV_SUCCESS && first == 0) {
            bvi_parallel_for((uint32_t)height,
                             threads_for(desc->threads, (size_t)width * (size_t)height),
                             level0_rows, &job);
            result = compress_level(desc, 0, out);
        }
    }
    const float *above = NULL;
    for (int i = 1; i < levels && result == BV_SUCCESS; i++) {
        int above_width = width, above_height = height;
        width = bvi_mip_next_size(width);
        height = bvi_mip_next_size(height);
        level_job job = {.source = i == 1 ? source : NULL, .above = above, .above_width = above_width,
                         .taps_x = taps, .taps_y = taps + width, .width = width, .height = height,
                         .means = i + 1 < levels ? means[i & 1] : NULL, .desc = desc,
                         .scratch = scratch, .stats = i == 1 ? counts : NULL};
        bvi_mip_taps(above_width, width, taps);
        bvi_mip_taps(above_height, height, taps + width);
        result = allocate_outputs(source, desc, i, width, height, out, &job);
        if (result == BV_SUCCESS) {
            bvi_parallel_for((uint32_t)height, threads_for(desc->threads, (size_t)width * (size_t)height),
                             level_rows, &job);
            result = compress_level(desc, i, out);
        }
        above = job.means;
    }
    out->stats = (bvi_normal_source_stats){
        .texels = (uint64_t)source->width * (uint64_t)source->height, .grey = true};
    for (int i = 0; i < BVI_PARALLEL_MAX_THREADS; i++) {
        bvi_normal_stats_merge(&out->stats, &counts[i]);
    }
    return result;
}

bv_result bvi_normal_maps_encode(const bvi_image *source, const bvi_normal_encode_desc *desc,
                                 bvi_normal_encoded *out)
{
    *out = (bvi_normal_encoded){0};
    bv_result result = check_request(source, desc);
    if (result != BV_SUCCESS) {
        return result;
    }
    int levels = bvi_mip_level_count(source->width, source->height);
    int first = desc->first_level < 0 ? 0 : desc->first_level >= levels ? levels - 1 : desc->first_level;
    for (int f = 0; f < desc->format_count; f++) {
        out->maps[f] = (bvi_encoded_map){.format = desc->formats[f], .first_level = first};
    }
    out->toksvig = (bvi_encoded_map){.format = BV_NORMAL_FORMAT_NONE, .first_level = first};
    /* Means of two levels, the one being made (odd levels in means[1], level 1 the largest) and
     * the one above; unit vectors and lengths of one row per worker. */
    size_t level1 = (size_t)bvi_mip_next_size(source->width) * (size_t)bvi_mip_next_size(source->height);
    size_t level2 = (size_t)bvi_mip_next_size(bvi_mip_next_size(source->width)) *
                    (size_t)bvi_mip_next_size(bvi_mip_next_size(source->height));
    int workers = bvi_thread_count(desc->threads);
    float *means[2] = {levels > 2 ? bvi_large_alloc(level2 * 3 * sizeof(float)) : NULL,
                       levels > 1 ? bvi_large_alloc(level1 * 3 * sizeof(float)) : NULL};
    float *scratch = bvi_large_alloc((size_t)workers * SCRATCH_PER_TEXEL * (size_t)source->width *
                                     sizeof(float));
    bvi_axis_taps *taps = bvi_large_alloc((size_t)(source->width + source->height) * sizeof *taps);
    if ((levels > 2 && !means[0]) || (levels > 1 && !means[1]) || !scratch || !taps) {
        result = bvi_fail(BV_ERROR_OUT_OF_MEMORY, "normal map of %dx%d: out of memory",
                          source->width, source->height);
    } else {
        result = encode_levels(source, desc, levels, means, taps, scratch, out);
    }
    bvi_large_free(means[0]);
    bvi_large_free(means[1]);
    bvi_large_free(scratch);
    bvi_large_free(taps);
    if (result != BV_SUCCESS) {
        bvi_normal_encoded_free(out);
    }
    return result;
}

void bvi_normal_encoded_free(bvi_normal_encoded *encoded)
{
    for (int f = 0; f < BVI_NORMAL_MAX_OUTPUTS; f++) {
        bvi_encoded_map_free(&encoded->maps[f]);
    }
    bvi_encoded_map_free(&encoded->toksvig);
    *encoded = (bvi_normal_encoded){0};
}
