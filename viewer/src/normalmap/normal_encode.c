/* Each storage format's encoder and its CPU decoder (the decoder mirrors
 * shaders/normal_decode.glsl, so that measured errors are the errors the renderer shows). */
#include "normal_formats.h"

#include "bc5.h"
#include "util/error.h"
#include "half_float.h"
#include "util/large_alloc.h"
#include "util/parallel.h"

#include <math.h>
#include <string.h>

static size_t blocks_of(int side)
{
    return (size_t)(side + 3) / 4;
}

size_t bvi_normal_level_gpu_bytes(bv_normal_format format, int width, int height)
{
    size_t texels = (size_t)width * (size_t)height;
    switch (format) {
    case BV_NORMAL_FORMAT_RGB8: return 3 * texels;
    case BV_NORMAL_FORMAT_RG8:
    case BV_NORMAL_FORMAT_OCT8: return 2 * texels;
    case BV_NORMAL_FORMAT_BC5:
    case BV_NORMAL_FORMAT_BC5_DRIVER: return 16 * blocks_of(width) * blocks_of(height);
    case BV_NORMAL_FORMAT_RGB16F: return 6 * texels;
    default: return 0;
    }
}

/* ---- encoding one texel ------------------------------------------------------------------------ */

/* Nearest 8-bit code of a value in [-1, 1]; written without libm calls, which -O2 keeps as
 * calls in this, the hottest loop of an upload. */
static inline uint8_t unorm8(float signed_value)
{
    float c = signed_value * 127.5f + 128.0f; /* (v + 1) / 2 * 255, + 0.5 to round */
    return c <= 0.0f ? 0 : c >= 255.0f ? 255 : (uint8_t)c;
}

static void oct_decode(const uint8_t code[2], float out[3])
{
    float ex = (float)code[0] * (2.0f / 255.0f) - 1.0f, ey = (float)code[1] * (2.0f / 255.0f) - 1.0f;
    float px = (ex + ey) * 0.5f, py = (ex - ey) * 0.5f;
    float v[3] = {px, py, 1.0f - fabsf(px) - fabsf(py)};
    float len = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int c = 0; c < 3; c++) {
        out[c] = v[c] / len; /* |v| >= 1/sqrt(3): never zero */
    }
}

/* Hemi-octahedral (see shaders/normal_decode.glsl): the projection onto |x| + |y| + z = 1,
 * rotated 45 degrees. Of the four codes around the exact point, the one that decodes closest to
 * n is kept (Cigolle et al. 2014, "precise" encoding): it halves the worst error of rounding.
 * Normals below the horizon are first laid onto it. */
static void oct_encode(const float n[3], uint8_t out[2])
{
    float z = fmaxf(n[2], 0.0f);
    float sum = fabsf(n[0]) + fabsf(n[1]) + z;
    float px = sum > 0.0f ? n[0] / sum : 0.0f, py = sum > 0.0f ? n[1] / sum : 0.0f;
    float e[2] = {px + py, px - py};
    float base[2];
    for (int c = 0; c < 2; c++) {
        base[c] = floorf(fminf(fmaxf((e[c] * 0.5f + 0.5f) * 255.0f, 0.0f), 254.0f));
    }
    float best = -2.0f;
    for (int dy = 0; dy < 2; dy++) {
        for (int dx = 0; dx < 2; dx++) {
            uint8_t code[2] = {(uint8_t)(base[0] + (float)dx), (uint8_t)(base[1] + (float)dy)};
            float d[3];
            oct_decode(code, d);
            float cosine = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
            if (cosine > best) {
                best = cosine;
                out[0] = code[0];
                out[1] = code[1];
            }
        }
    }
}

/* ---- encoding a level ---------------------------------------------------------------------------- */

typedef struct encode_job {
    const bvi_image *source; /* level 0 only: the stored bytes */
    const bvi_normal_level *level;
    bv_normal_format format;
    uint8_t *out;
} encode_job;

void bvi_normal_copy_stored(const bvi_image *source, size_t first, size_t count, int kept, uint8_t *out)
{
    int channels = source->channels;
    const uint8_t *in = &source->pixels[first * (size_t)channels];
    if (channels == kept) {
        memcpy(out, in, count * (size_t)kept);
        return;
    }
    for (size_t i = 0; i < count; i++) {
        for (int c = 0; c < kept; c++) {
            out[i * (size_t)kept + (size_t)c] = in[i * (size_t)channels + (size_t)(channels >= 3 ? c : 0)];
        }
    }
}

void bvi_normal_encode_texels(bv_normal_format format, const float *normals, size_t count, uint8_t *out)
{
    switch (format) {
    case BV_NORMAL_FORMAT_RGB8:
        for (size_t i = 0; i < 3 * count; i++) {
            out[i] = unorm8(normals[i]);
        }
        break;
    case BV_NORMAL_FORMAT_RG8:
    case BV_NORMAL_FORMAT_BC5:
    case BV_NORMAL_FORMAT_BC5_DRIVER:
        for (size_t i = 0; i < count; i++) {
            out[2 * i] = unorm8(normals[3 * i]);
            out[2 * i + 1] = unorm8(normals[3 * i + 1]);
        }
        break;
    case BV_NORMAL_FORMAT_OCT8:
        for (size_t i = 0; i < count; i++) {
            oct_encode(&normals[3 * i], &out[2 * i]);
        }
        break;
    case BV_NORMAL_FORMAT_RGB16F:
        for (size_t i = 0; i < 3 * count; i++) {
            bvi_half_store(normals[i], &out[2 * i]);
        }
        break;
    default: break;
    }
}

size_t bvi_normal_texel_bytes(bv_normal_format format)
{
    return format == BV_NORMAL_FORMAT_RGB8     ? 3
           : format == BV_NORMAL_FORMAT_RGB16F ? 6
                                               : 2;
}

/* Rows, so that threads get rows, not texels. */
static void encode_rows(uint32_t begin, uint32_t end, int worker, void *user)
{
    (void)worker;
    const encode_job *job = user;
    size_t width = (size_t)job->level->width, bytes = bvi_normal_texel_bytes(job->format);
    for (uint32_t y = begin; y < end; y++) {
        size_t first = (size_t)y * width;
        uint8_t *out = &job->out[first * bytes];
        if (job->source) {
            bvi_normal_copy_stored(job->source, first, width, (int)bytes, out);
        } else {
            bvi_normal_encode_texels(job->format, &job->level->normals[3 * first], width, out);
        }
    }
}


static bv_result encode_level(const bvi_image *source, const bvi_normal_level *level,
                              bv_normal_format format, int threads, bvi_encoded_level *out)
{
    size_t texels = (size_t)level->width * (size_t)level->height;
    *out = (bvi_encoded_level){.width = level->width, .height = level->height};
    out->bytes = bvi_normal_level_gpu_bytes(format, level->width, level->height);
    /* BC5 encodes from red and green bytes: made first, then compressed. */
    uint8_t *texel_data = bvi_large_alloc(texels * bvi_normal_texel_bytes(format));
    if (!texel_data) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "normal map encoding: out of memory");
    }
    encode_job job = {source, level, format, texel_data};
    bvi_parallel_for((uint32_t)level->height, texels < 65536 ? 1 : threads, encode_rows, &job);
    if (format != BV_NORMAL_FORMAT_BC5) {
        out->data = texel_data;
        return BV_SUCCESS;
    }
    out->data = bvi_large_alloc(out->bytes);
    if (!out->data) {
        bvi_large_free(texel_data);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "normal map encoding: out of memory");
    }
    bvi_bc5_encode_image(texel_data, (uint32_t)level->width, (uint32_t)level->height, 2, out->data, threads);
    bvi_large_free(texel_data);
    return BV_SUCCESS;
}

bool bvi_normal_keeps_bytes(bv_normal_format format)
{
    return format == BV_NORMAL_FORMAT_RGB8 || format == BV_NORMAL_FORMAT_RG8 ||
           format == BV_NORMAL_FORMAT_BC5 || format == BV_NORMAL_FORMAT_BC5_DRIVER;
}

bv_result bvi_normal_map_encode(const bvi_image *source, const bvi_normal_chain *chain,
                                bv_normal_format format, int threads, bvi_encoded_map *out)
{
    return bvi_normal_map_encode_from(source, chain, format, 0, threads, out);
}

bv_result bvi_normal_map_encode_from(const bvi_image *source, const bvi_normal_chain *chain,
                                     bv_normal_format format, int first_level, int threads,
                                     bvi_encoded_map *out)
{
    int last = chain->level_count - 1;
    first_level = first_level < 0 ? 0 : first_level > last ? last : first_level;
    *out = (bvi_encoded_map){.format = format, .first_level = first_level};
    if (!bvi_normal_level_gpu_bytes(format, 1, 1)) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "normal format %d cannot be encoded", (int)format);
    }
    bool keeps_bytes = bvi_normal_keeps_bytes(format);
    bv_result result = BV_SUCCESS;
    for (int i = first_level; i < chain->level_count && result == BV_SUCCESS; i++) {
        const bvi_image *stored = (i == 0 && keeps_bytes && source) ? source : NULL;
        result = encode_level(stored, &chain->levels[i], format, threads, &out->levels[i]);
        out->level_count = i + 1;
    }
    if (result != BV_SUCCESS) {
        bvi_encoded_map_free(out);
    }
    return result;
}

void bvi_encoded_map_free(bvi_encoded_map *map)
{
    for (int i = 0; i < map->level_count; i++) {
        if (!map->levels[i].borrowed) {
            bvi_large_free(map->levels[i].data);
        }
    }
    *map = (bvi_encoded_map){0};
}

/* ---- decoding, as the shader does ------------------------------------------------------------- */

static void normalize_into(float x, float y, float z, float *out)
{
    float len = sqrtf(x * x + y * y + z * z);
    if (len > 0.0f) {
        out[0] = x / len;
        out[1] = y / len;
        out[2] = z / len;
    } else {
        out[0] = out[1] = 0.0f;
        out[2] = 1.0f;
    }
}

static void rebuild_z(float r, float g, float *out)
{
    float x = r * 2.0f - 1.0f, y = g * 2.0f - 1.0f;
    normalize_into(x, y, sqrtf(fmaxf(0.0f, 1.0f - x * x - y * y)), out);
}

void bvi_normal_level_decode(bv_normal_format format, const bvi_encoded_level *level,
                             float *out_normals)
{
    size_t texels = (size_t)level->width * (size_t)level->height;
    const uint8_t *data = level->data;
    const float unorm = 1.0f / 255.0f;
    if (format == BV_NORMAL_FORMAT_BC5) {
        /* The palette as exact fractions, two floats per texel, decoded into the output's
         * first two thirds and expanded from the end so that nothing is overwritten early. */
        bvi_bc5_decode_image(data, (uint32_t)level->width, (uint32_t)level->height, out_normals);
        for (size_t i = texels; i-- > 0;) {
            float r = out_normals[2 * i], g = out_normals[2 * i + 1];
            rebuild_z(r, g, &out_normals[3 * i]);
        }
        return;
    }
    for (size_t i = 0; i < texels; i++) {
        float *n = &out_normals[3 * i];
        switch (format) {
        case BV_NORMAL_FORMAT_RGB8:
            normalize_into((float)data[3 * i] * (2.0f * unorm) - 1.0f,
                           (float)data[3 * i + 1] * (2.0f * unorm) - 1.0f,
                           (float)data[3 * i + 2] * (2.0f * unorm) - 1.0f, n);
            break;
        case BV_NORMAL_FORMAT_RG8:
        case BV_NORMAL_FORMAT_BC5_DRIVER:
            rebuild_z((float)data[2 * i] * unorm, (float)data[2 * i + 1] * unorm, n);
            break;
        case BV_NORMAL_FORMAT_OCT8: oct_decode(&data[2 * i], n); break;
        case BV_NORMAL_FORMAT_RGB16F:
            normalize_into(bvi_half_load(&data[6 * i]), bvi_half_load(&data[6 * i + 2]),
                           bvi_half_load(&data[6 * i + 4]), n);
            break;
        default: n[0] = n[1] = 0.0f; n[2] = 1.0f; break;
        }
    }
}
