/* An image used as a normal map, measured: texels off the hemisphere or off unit length, grey
 * images (height maps), and the green-channel convention.
 *
 * The convention: a tangent-space normal n = (x, y, z) made from a height field h is
 * proportional to (-dh/du, -dh/dv, 1), so the field g = (-x/z, -y/z) is the gradient of h, and a
 * gradient has no curl: dg_v/du - dg_u/dv = 0. Read in the wrong convention, g_v changes sign
 * and the curl becomes 2 dg_v/du, as large as the map's relief. So the curl of the map read both
 * ways tells which way it integrates. In image axes (column c to the right, row r down) and
 * with green up (+Y, glTF's): g = (dh/dc, dh/dr) = (-x/z, +y/z). Per 2x2 cell, with
 * A = d(y/z)/dc and B = d(-x/z)/dr, the curl is A - B as stored and -A - B flipped; their
 * energies E_s = sum (A - B)^2 and E_f = sum (A + B)^2 add up to twice the relief's, and
 * (E_f - E_s) / (E_f + E_s) = 2 sum AB / sum (A^2 + B^2) is +1 for a +Y gradient field, -1 for
 * a -Y one and 0 for a map with no preference (noise, or no relief). The score is the mean
 * over the first mip levels (the float chain's, each averaging 2x2 texels of the one above):
 * JPEG's block noise has no curl preference and weakens level 0's score, and fades with the
 * averaging, while a height field's relief stays. A map whose relief runs along one axis only
 * (ribs) has A = B = 0: either reading integrates, and the score says nothing. */
#include "inspect_map.h"

#include "util/error.h"
#include "util/parallel.h"

#include <math.h>
#include <string.h>

/* Normals nearer the horizon than this give slopes too steep to difference (z = 0.1: 84 deg). */
#define Z_FLOOR 0.1f
/* A map is a height map when at least this share of its texels is grey (see near_grey). */
#define HEIGHT_MAP_SHARE 0.9
/* The levels scored: 0 to 3 (down to 1/8 of the map's side), those of 16x16 texels or more. */
#define GREEN_LEVELS 4
#define GREEN_MIN_SIDE 16

typedef struct curl_job {
    const bvi_normal_level *level;
    double as_stored[BVI_PARALLEL_MAX_THREADS], flipped[BVI_PARALLEL_MAX_THREADS];
    uint64_t cells[BVI_PARALLEL_MAX_THREADS];
} curl_job;

/* A texel's p = y / z and q = -x / z, or not usable (z at or under the floor). */
typedef struct slope {
    float p, q;
    bool usable;
} slope;

static slope slope_of(const float *n)
{
    slope s = {.usable = n[2] > Z_FLOOR};
    if (s.usable) {
        float inverse = 1.0f / n[2];
        s.p = n[1] * inverse;
        s.q = -n[0] * inverse;
    }
    return s;
}

static void curl_rows(uint32_t begin, uint32_t end, int worker, void *user)
{
    curl_job *job = user;
    const bvi_normal_level *level = job->level;
    size_t width = (size_t)level->width;
    double stored = 0.0, flipped = 0.0;
    uint64_t cells = 0;
    for (uint32_t r = begin; r < end; r++) {
        const float *row = &level->normals[3 * (size_t)r * width], *next = row + 3 * width;
        /* The cell's left column is the previous cell's right one. */
        slope left[2] = {slope_of(row), slope_of(next)};
        for (size_t c = 0; c + 1 < width; c++) {
            slope right[2] = {slope_of(&row[3 * (c + 1)]), slope_of(&next[3 * (c + 1)])};
            if (left[0].usable && left[1].usable && right[0].usable && right[1].usable) {
                /* A = dp/dc and B = dq/dr over the cell, from its four corners. */
                double a = 0.5 * ((double)(right[0].p + right[1].p) - (double)(left[0].p + left[1].p));
                double b = 0.5 * ((double)(left[1].q + right[1].q) - (double)(left[0].q + right[0].q));
                stored += (a - b) * (a - b);
                flipped += (a + b) * (a + b);
                cells++;
            }
            left[0] = right[0];
            left[1] = right[1];
        }
    }
    job->as_stored[worker] += stored;
    job->flipped[worker] += flipped;
    job->cells[worker] += cells;
}

bvi_curl_energy bvi_normal_level_curl(const bvi_normal_level *level, int threads)
{
    curl_job job;
    memset(&job, 0, sizeof job);
    job.level = level;
    bvi_curl_energy energy = {0};
    if (level->height < 2 || level->width < 2) {
        return energy;
    }
    bvi_parallel_for((uint32_t)level->height - 1, threads, curl_rows, &job);
    for (int w = 0; w < BVI_PARALLEL_MAX_THREADS; w++) {
        energy.as_stored += job.as_stored[w];
        energy.flipped += job.flipped[w];
        energy.cells += job.cells[w];
    }
    return energy;
}

/* The mean over the levels with any relief of each reading's share of the curl energy. */
static void decide_green(const bvi_normal_chain *chain, double min_confidence, int threads,
                         bv_inspect_normal_map *out)
{
    double stored = 0.0, flipped = 0.0;
    int scored = 0;
    for (int i = 0; i < chain->level_count; i++) {
        const bvi_normal_level *level = &chain->levels[i];
        if (level->width < GREEN_MIN_SIDE || level->height < GREEN_MIN_SIDE) {
            break;
        }
        bvi_curl_energy energy = bvi_normal_level_curl(level, threads);
        double total = energy.as_stored + energy.flipped;
        if (total > 0.0) {
            stored += energy.as_stored / total;
            flipped += energy.flipped / total;
            scored++;
        }
    }
    out->green = BV_GREEN_UNDETERMINED;
    if (scored == 0) {
        return; /* no relief that tells: either reading integrates */
    }
    out->curl_as_stored = stored / scored;
    out->curl_flipped = flipped / scored;
    out->green_confidence = fabs(out->curl_flipped - out->curl_as_stored);
    if (out->green_confidence >= min_confidence) {
        out->green = out->curl_as_stored < out->curl_flipped ? BV_GREEN_OPENGL : BV_GREEN_DIRECTX;
    }
}

/* Some tools write z as b / 255 instead of 2b / 255 - 1 (z is never negative, so they keep the
 * whole byte for it). Such a map is far from unit length as glTF decodes it and unit otherwise. */
static uint64_t count_unit_as_unsigned_z(const bvi_image *image)
{
    uint64_t count = 0;
    size_t texels = (size_t)image->width * (size_t)image->height;
    for (size_t i = 0; image->channels >= 3 && i < texels; i++) {
        const uint8_t *t = &image->pixels[i * (size_t)image->channels];
        float x = t[0] / 127.5f - 1.0f, y = t[1] / 127.5f - 1.0f;
        float signed_z = t[2] / 127.5f - 1.0f, unsigned_z = t[2] / 255.0f;
        /* | |v| - 1 | > 0.1 as |v|^2 outside [0.9^2, 1.1^2]. */
        float as_gltf = x * x + y * y + signed_z * signed_z;
        float as_unsigned = x * x + y * y + unsigned_z * unsigned_z;
        count += (as_gltf < 0.81f || as_gltf > 1.21f) && as_unsigned >= 0.81f && as_unsigned <= 1.21f;
    }
    return count;
}

bv_result bvi_inspect_normal_map(const bvi_image *image, double green_min_confidence, int threads,
                                 bv_inspect_normal_map *out)
{
    bvi_normal_chain chain;
    bvi_normal_source_stats stats;
    bv_result result = bvi_normal_chain_build_levels(image, threads, GREEN_LEVELS, &chain, &stats);
    if (result != BV_SUCCESS) {
        return result;
    }
    out->width = image->width;
    out->height = image->height;
    out->channels = image->channels;
    out->texels = stats.texels;
    out->below_horizon = stats.below_horizon;
    out->far_from_unit = stats.far_from_unit;
    out->grey = stats.grey;
    out->near_grey = stats.near_grey;
    out->height_map = stats.grey || (double)stats.near_grey >= HEIGHT_MAP_SHARE * (double)stats.texels;
    out->unit_as_unsigned_z = stats.far_from_unit ? count_unit_as_unsigned_z(image) : 0;
    if (!out->height_map) {
        decide_green(&chain, green_min_confidence, threads, out);
    }
    bvi_normal_chain_free(&chain);
    return BV_SUCCESS;
}
