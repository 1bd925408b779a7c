/* Filtered importance sampling (Krivanek and Colbert, "Real-time Shading with Filtered
 * Importance Sampling", and GPU Gems 3 chapter 20): each sample of a lobe reads the radiance
 * from the mip whose texels cover the solid angle that sample stands for,
 * lod = 1/2 log2(omega_s / omega_p) + 1 with omega_s = 1 / (N pdf) and omega_p a finest texel's
 * mean solid angle, so that a few hundred samples give a smooth result with no fireflies.
 *
 * The view is the normal (V = N, as every split-sum prefilter assumes), so the samples in the
 * normal's frame, their weights and their mips are the same for every texel of a level: they
 * are tabulated once per level and each texel only turns them into its frame.
 *
 * GGX: half vectors importance-sampled from D (Walter et al. 2007, as the Sample Viewer's
 * ibl_filtering.frag), L the reflection of V, pdf(L) = D / 4, weight N.L (Karis 2013).
 * Charlie (sheen, Estevez and Kulla 2017): the Sample Viewer samples H from D_Charlie and
 * reflects; with V = N a reflected L is above the horizon only where theta_H < 45 degrees,
 * which D_Charlie leaves at a fraction 2^-(1 + 1/(2 alpha)) of its samples (none of its 64 at
 * sheen roughness 0.2, so its low levels come out black). Here L is sampled uniformly over the
 * hemisphere and weighted by D_Charlie(N.H) N.L: the same integrand, never empty. */
#include "prefilter.h"

#include "cube_map.h"
#include "spherical_harmonics.h"

#include "normalmap/half_float.h"
#include "util/error.h"
#include "util/parallel.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846
#define GGX_SAMPLES 256
#define SHEEN_SAMPLES 256
#define LOD_BIAS 1.0f
#define LAST_EDGE 8
#define CHUNK 256

typedef struct lobe_sample {
    float l[3];    /* in the normal's frame, z along the normal */
    float weight;  /* normalised over the table */
    float lod;
} lobe_sample;

static int log2_int(int n)
{
    int l = 0;
    while ((1 << (l + 1)) <= n) {
        l++;
    }
    return l;
}

void bvi_prefilter_shape(int specular_edge, int *specular_levels, int *sheen_edge, int *sheen_levels)
{
    int s = log2_int(specular_edge) - log2_int(LAST_EDGE) + 1;
    *specular_levels = s < 1 ? 1 : s > BVI_ENVIRONMENT_MAX_LEVELS ? BVI_ENVIRONMENT_MAX_LEVELS : s;
    int e = specular_edge / 4 < 16 ? 16 : specular_edge / 4;
    *sheen_edge = e;
    *sheen_levels = log2_int(e) - log2_int(LAST_EDGE) + 1;
}

/* Hammersley's point i of n (Dammertz's note): (i / n, the radical inverse of i in base 2). */
static void hammersley(uint32_t i, uint32_t n, double *x, double *y)
{
    uint32_t bits = i;
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    *x = (double)i / (double)n;
    *y = (double)bits * 2.3283064365386963e-10;
}

static float sample_lod(double pdf, int count, int base_edge)
{
    double omega_s = 1.0 / ((double)count * pdf);
    double omega_p = 4.0 * PI / (6.0 * (double)base_edge * base_edge);
    double lod = 0.5 * log2(omega_s / omega_p) + LOD_BIAS;
    return lod < 0.0 ? 0.0f : (float)lod;
}

/* GGX at perceptual roughness r (alpha = r^2): returns the table's length. */
static int ggx_table(double roughness, int base_edge, lobe_sample *table)
{
    double alpha = roughness * roughness, a2 = alpha * alpha, total = 0.0;
    int kept = 0;
    for (int i = 0; i < GGX_SAMPLES; i++) {
        double x, y;
        hammersley((uint32_t)i, GGX_SAMPLES, &x, &y);
        double cos_h = sqrt((1.0 - y) / (1.0 + (a2 - 1.0) * y)), sin_h = sqrt(1.0 - cos_h * cos_h);
        double phi = 2.0 * PI * x;
        double n_dot_l = 2.0 * cos_h * cos_h - 1.0;
        if (n_dot_l <= 0.0) {
            continue;
        }
        double denominator = cos_h * cos_h * (a2 - 1.0) + 1.0;
        double d = a2 / (PI * denominator * denominator);
        lobe_sample *s = &table[kept++];
        s->l[0] = (float)(2.0 * cos_h * sin_h * cos(phi));
        s->l[1] = (float)(2.0 * cos_h * sin_h * sin(phi));
        s->l[2] = (float)n_dot_l;
        s->weight = (float)n_dot_l;
        s->lod = sample_lod(d / 4.0, GGX_SAMPLES, base_edge);
        total += n_dot_l;
    }
    for (int i = 0; i < kept; i++) {
        table[i].weight = (float)(table[i].weight / total);
    }
    return kept;
}

/* Charlie at sheen roughness r (alpha = r^2), L uniform over the hemisphere (pdf 1 / 2pi). The
 * weights are formed as logarithms relative to their largest, since sin^(1/alpha) underflows. */
static int sheen_table(double roughness, int base_edge, lobe_sample *table, double *log_weight)
{
    double alpha = roughness * roughness < 1e-3 ? 1e-3 : roughness * roughness;
    double largest = -INFINITY;
    float lod = sample_lod(1.0 / (2.0 * PI), SHEEN_SAMPLES, base_edge);
    for (int i = 0; i < SHEEN_SAMPLES; i++) {
        double x, y;
        hammersley((uint32_t)i, SHEEN_SAMPLES, &x, &y);
        double cos_l = 1.0 - y, sin_l = sqrt(1.0 - cos_l * cos_l), phi = 2.0 * PI * x;
        double sin2_h = 0.5 * (1.0 - cos_l); /* H halfway between N and L */
        table[i].l[0] = (float)(sin_l * cos(phi));
        table[i].l[1] = (float)(sin_l * sin(phi));
        table[i].l[2] = (float)cos_l;
        table[i].lod = lod;
        log_weight[i] = sin2_h > 0.0 ? 0.5 / alpha * log(sin2_h) + log(cos_l) : -INFINITY;
        largest = log_weight[i] > largest ? log_weight[i] : largest;
    }
    double total = 0.0;
    for (int i = 0; i < SHEEN_SAMPLES; i++) {
        log_weight[i] = exp(log_weight[i] - largest);
        total += log_weight[i];
    }
    for (int i = 0; i < SHEEN_SAMPLES; i++) {
        table[i].weight = (float)(log_weight[i] / total);
    }
    return SHEEN_SAMPLES;
}

/* An orthonormal frame around unit n without a singularity (Duff et al., "Building an
 * Orthonormal Basis, Revisited", JCGT 2017). */
static void frame(const float n[3], float t[3], float b[3])
{
    float sign = n[2] >= 0.0f ? 1.0f : -1.0f;
    float a = -1.0f / (sign + n[2]), c = n[0] * n[1] * a;
    t[0] = 1.0f + sign * n[0] * n[0] * a;
    t[1] = sign * c;
    t[2] = -sign * n[0];
    b[0] = c;
    b[1] = sign + n[1] * n[1] * a;
    b[2] = -n[1];
}

typedef struct lobe_job {
    const bvi_cube_float *source;
    const lobe_sample *table;
    int count, edge;
    uint16_t *out;
} lobe_job;

static void filter_texels(uint32_t begin, uint32_t end, int worker, void *user)
{
    (void)worker;
    const lobe_job *job = user;
    int e = job->edge;
    for (uint32_t index = begin; index < end; index++) {
        int face = (int)(index / (uint32_t)(e * e)), rest = (int)(index % (uint32_t)(e * e));
        float n[3], t[3], b[3], sum[3] = {0.0f, 0.0f, 0.0f};
        bvi_cube_direction(face, ((float)(rest % e) + 0.5f) / (float)e,
                           ((float)(rest / e) + 0.5f) / (float)e, n);
        frame(n, t, b);
        for (int k = 0; k < job->count; k++) {
            const lobe_sample *s = &job->table[k];
            float l[3], radiance[3];
            for (int c = 0; c < 3; c++) {
                l[c] = t[c] * s->l[0] + b[c] * s->l[1] + n[c] * s->l[2];
            }
            bvi_cube_float_sample(job->source, l, s->lod, radiance);
            for (int c = 0; c < 3; c++) {
                sum[c] += radiance[c] * s->weight;
            }
        }
        for (int c = 0; c < 3; c++) {
            job->out[(size_t)index * 3 + c] = bvi_half_from_float(sum[c]);
        }
    }
}

static void filter_level(const bvi_cube_float *source, const lobe_sample *table, int count,
                         int edge, uint16_t *out)
{
    lobe_job job = {source, table, count, edge, out};
    bvi_parallel_chunks((uint32_t)(6 * edge * edge), CHUNK, 0, filter_texels, &job);
}

typedef struct base_job {
    const bvi_panorama *panorama;
    int edge, sub;
    float *out;
} base_job;

/* The finest cube level: each texel the mean of sub x sub bilinear reads of the panorama. */
static void base_texels(uint32_t begin, uint32_t end, int worker, void *user)
{
    (void)worker;
    const base_job *job = user;
    int e = job->edge, sub = job->sub;
    float scale = 1.0f / (float)(sub * sub);
    for (uint32_t index = begin; index < end; index++) {
        int face = (int)(index / (uint32_t)(e * e)), rest = (int)(index % (uint32_t)(e * e));
        int i = rest % e, j = rest / e;
        float sum[3] = {0.0f, 0.0f, 0.0f};
        for (int y = 0; y < sub; y++) {
            for (int x = 0; x < sub; x++) {
                float d[3], u, v, rgb[3];
                bvi_cube_direction(face, ((float)i + ((float)x + 0.5f) / (float)sub) / (float)e,
                                   ((float)j + ((float)y + 0.5f) / (float)sub) / (float)e, d);
                bvi_panorama_uv(d, &u, &v);
                bvi_panorama_sample(job->panorama, u, v, rgb);
                sum[0] += rgb[0];
                sum[1] += rgb[1];
                sum[2] += rgb[2];
            }
        }
        float *o = job->out + (size_t)index * 3;
        o[0] = sum[0] * scale;
        o[1] = sum[1] * scale;
        o[2] = sum[2] * scale;
    }
}

static bv_result source_cube(const bvi_panorama *panorama, int edge, bvi_cube_float *out)
{
    bv_result result = bvi_cube_float_alloc(edge, log2_int(edge) + 1, out);
    if (result != BV_SUCCESS) {
        return result;
    }
    /* A cube texel spans about width / (4 edge) panorama texels across: read at least 2 x 2 per
     * texel, more where the panorama is finer, so that it is averaged rather than aliased. */
    int sub = 2 * ((panorama->width + 4 * edge - 1) / (4 * edge));
    base_job job = {panorama, edge, sub < 2 ? 2 : sub > 8 ? 8 : sub, out->level[0]};
    bvi_parallel_chunks((uint32_t)(6 * edge * edge), CHUNK, 0, base_texels, &job);
    bvi_cube_float_box_mips(out);
    return BV_SUCCESS;
}

static void to_halves(const float *values, size_t count, uint16_t *out)
{
    for (size_t i = 0; i < count; i++) {
        out[i] = bvi_half_from_float(values[i]);
    }
}

/* Level 0 of the GGX chain is the environment itself (roughness 0); the others are filtered. */
static void specular_chain(const bvi_cube_float *source, lobe_sample *table, bvi_cube_chain *chain)
{
    size_t e = (size_t)chain->edge;
    to_halves(source->level[0], 6 * e * e * 3, chain->level[0]);
    for (int i = 1; i < chain->levels; i++) {
        int count = ggx_table((double)i / (double)(chain->levels - 1), source->edge, table);
        filter_level(source, table, count, bvi_cube_level_edge(chain->edge, i), chain->level[i]);
    }
}

static void sheen_chain(const bvi_cube_float *source, lobe_sample *table, double *scratch,
                        bvi_cube_chain *chain)
{
    for (int i = 0; i < chain->levels; i++) {
        double roughness = chain->levels > 1 ? (double)i / (double)(chain->levels - 1) : 1.0;
        int count = sheen_table(roughness, source->edge, table, scratch);
        filter_level(source, table, count, bvi_cube_level_edge(chain->edge, i), chain->level[i]);
    }
}

bv_result bvi_environment_prefilter(const bvi_panorama *panorama, int specular_edge,
                                    bv_environment *out)
{
    int specular_levels, sheen_edge, sheen_levels;
    bvi_prefilter_shape(specular_edge, &specular_levels, &sheen_edge, &sheen_levels);
    memset(&out->specular, 0, sizeof out->specular);
    memset(&out->sheen, 0, sizeof out->sheen);
    bvi_cube_float source;
    bv_result result = source_cube(panorama, specular_edge, &source);
    if (result != BV_SUCCESS) {
        return result;
    }
    lobe_sample *table = malloc(sizeof(lobe_sample) * (GGX_SAMPLES + SHEEN_SAMPLES));
    double *scratch = malloc(sizeof(double) * SHEEN_SAMPLES);
    if (!table || !scratch ||
        bvi_cube_chain_alloc(specular_edge, specular_levels, &out->specular) != BV_SUCCESS ||
        bvi_cube_chain_alloc(sheen_edge, sheen_levels, &out->sheen) != BV_SUCCESS) {
        free(table);
        free(scratch);
        bvi_cube_float_free(&source);
        bvi_cube_chain_free(&out->specular);
        bvi_cube_chain_free(&out->sheen);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "environment: out of memory for the prefilter");
    }
    specular_chain(&source, table, &out->specular);
    sheen_chain(&source, table, scratch, &out->sheen);
    bvi_sh_irradiance(&source, out->sh);
    free(table);
    free(scratch);
    bvi_cube_float_free(&source);
    return BV_SUCCESS;
}
