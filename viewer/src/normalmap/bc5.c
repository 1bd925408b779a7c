/* BC5 (RGTC2) encoding: each channel is a BC4 block of two 8-bit endpoints and sixteen 3-bit codes.
 * The endpoint search is in bc5_search.h (its palettes and scales described there), built here for
 * the baseline instruction set (SSE2 on x86-64; plain C elsewhere or with BV_BC5_SCALAR) and in
 * bc5_avx2.c for AVX2, which bvi_bc4_encode_block uses where the processor has it. Both choose the
 * same blocks, bit for bit. */
#include "bc5.h"

#include "bc5_search.h"
#include "util/parallel.h"

#include <stdbool.h>
#include <string.h>

#if defined(BV_BC5_HAVE_AVX2) && !defined(BV_BC5_SCALAR)
#define BC5_DISPATCH 1
#endif

/* ---- the encoder's paths ---------------------------------------------------------------------------- */

static bvi_bc5_path selected_path = BVI_BC5_PATH_BEST;

static bool avx2_available(void)
{
#ifdef BC5_DISPATCH
    return __builtin_cpu_supports("avx2");
#else
    return false;
#endif
}

bool bvi_bc5_select_path(bvi_bc5_path path)
{
    if (path == BVI_BC5_PATH_AVX2 && !avx2_available()) {
        return false;
    }
    selected_path = path;
    return true;
}

void bvi_bc4_encode_block(const uint8_t values[16], uint8_t out[8])
{
#ifdef BC5_DISPATCH
    if (selected_path == BVI_BC5_PATH_AVX2 || (selected_path == BVI_BC5_PATH_BEST && avx2_available())) {
        bvi_bc4_encode_block_avx2(values, out);
        return;
    }
#endif
    encode_bc4_block(values, out);
}

void bvi_bc4_encode_block_minmax(const uint8_t values[16], uint8_t out[8])
{
    int32_t lo, hi;
    min_max(values, &lo, &hi);
    /* Like stb_dxt, e0 = max and e1 = min; a constant block then falls into the 6-value mode,
     * where code 0 (e0) is exact. */
    bc4_fit fit = {lo == hi ? MODE_6 : MODE_8, lo, hi, 0};
    write_fit(values, &fit, out);
}

void bvi_bc4_encode_block_exhaustive(const uint8_t values[16], uint8_t out[8])
{
    scaled_values s;
    scale_values(values, &s);
    bc4_fit best = {MODE_8, 0, 0, UINT32_MAX};
    for (int32_t e0 = 0; e0 < 256 && best.error > 0; e0++) {
        for (int32_t e1 = 0; e1 < 256; e1++) {
            bool eight = e0 > e1;
            bc4_mode mode = eight ? MODE_8 : MODE_6;
            int32_t l = eight ? e1 : e0, h = eight ? e0 : e1;
            uint32_t e = eight ? error_8(&s, l, h) * SCALE_8_TO_35 : error_6(&s, l, h) * SCALE_6_TO_35;
            if (e < best.error) {
                best = (bc4_fit){mode, l, h, e};
            }
        }
    }
    write_fit(values, &best, out);
}

/* ---- decoding ----------------------------------------------------------------------------------- */

void bvi_bc4_decode_block(const uint8_t block[8], float out[16])
{
    uint32_t e0 = block[0], e1 = block[1];
    /* Entries as the exact fractions of the table, then rounded once to float. */
    float palette[8];
    palette[0] = (float)(e0 / 255.0);
    palette[1] = (float)(e1 / 255.0);
    if (e0 > e1) {
        for (uint32_t i = 2; i < 8; i++) {
            palette[i] = (float)(((8 - i) * e0 + (i - 1) * e1) / (7.0 * 255.0));
        }
    } else {
        for (uint32_t i = 2; i < 6; i++) {
            palette[i] = (float)(((6 - i) * e0 + (i - 1) * e1) / (5.0 * 255.0));
        }
        palette[6] = 0.0f;
        palette[7] = 1.0f;
    }
    uint64_t bits = 0;
    for (int b = 0; b < 6; b++) {
        bits |= (uint64_t)block[2 + b] << (8 * b);
    }
    for (int i = 0; i < 16; i++) {
        out[i] = palette[(bits >> (3 * i)) & 7];
    }
}

/* ---- images ------------------------------------------------------------------------------------- */

typedef struct image_job {
    const uint8_t *pixels;
    uint32_t width, height, channels, blocks_across;
    uint8_t *blocks;
} image_job;

static inline void gather_inside(const uint8_t *row, size_t stride, uint32_t channels, uint32_t green_channel,
                                 uint8_t red[16], uint8_t green[16])
{
    for (uint32_t y = 0; y < 4; y++, row += stride) {
        for (uint32_t x = 0; x < 4; x++) {
            red[4 * y + x] = row[x * channels];
            green[4 * y + x] = row[x * channels + green_channel];
        }
    }
}

/* The two channels of the block at (bx, by), edges replicating the last row and column. */
static void gather_block(const image_job *job, uint32_t bx, uint32_t by, uint8_t red[16], uint8_t green[16])
{
    uint32_t channels = job->channels, green_channel = channels > 1 ? 1 : 0;
    size_t stride = (size_t)job->width * channels;
    if (bx * 4 + 4 <= job->width && by * 4 + 4 <= job->height) {
        /* Inside the image: no edge to replicate; the usual channel counts as constants. */
        const uint8_t *row = job->pixels + (size_t)by * 4 * stride + (size_t)bx * 4 * channels;
        switch (channels) {
        case 2: gather_inside(row, stride, 2, 1, red, green); break;
        case 3: gather_inside(row, stride, 3, 1, red, green); break;
        case 4: gather_inside(row, stride, 4, 1, red, green); break;
        default: gather_inside(row, stride, channels, green_channel, red, green); break;
        }
        return;
    }
    for (uint32_t y = 0; y < 4; y++) {
        uint32_t sy = by * 4 + y < job->height ? by * 4 + y : job->height - 1;
        const uint8_t *row = job->pixels + (size_t)sy * stride;
        for (uint32_t x = 0; x < 4; x++) {
            uint32_t sx = bx * 4 + x < job->width ? bx * 4 + x : job->width - 1;
            const uint8_t *texel = row + (size_t)sx * channels;
            red[4 * y + x] = texel[0];
            green[4 * y + x] = texel[green_channel];
        }
    }
}

static void encode_blocks(uint32_t begin, uint32_t end, int worker, void *user)
{
    (void)worker;
    const image_job *job = user;
    for (uint32_t b = begin; b < end; b++) {
        uint8_t red[16], green[16];
        gather_block(job, b % job->blocks_across, b / job->blocks_across, red, green);
        bvi_bc4_encode_block(red, job->blocks + (size_t)b * 16);
        bvi_bc4_encode_block(green, job->blocks + (size_t)b * 16 + 8);
    }
}

void bvi_bc5_encode_image(const uint8_t *pixels, uint32_t width, uint32_t height, uint32_t channels,
                          uint8_t *blocks, int threads)
{
    if (width == 0 || height == 0 || channels == 0) {
        return;
    }
    uint32_t across = (width + 3) / 4, down = (height + 3) / 4;
    image_job job = {pixels, width, height, channels, across, blocks};
    bvi_parallel_for(across * down, threads, encode_blocks, &job);
}

void bvi_bc5_decode_image(const uint8_t *blocks, uint32_t width, uint32_t height, float *rg)
{
    uint32_t across = (width + 3) / 4, down = (height + 3) / 4;
    for (uint32_t by = 0; by < down; by++) {
        for (uint32_t bx = 0; bx < across; bx++) {
            const uint8_t *block = blocks + ((size_t)by * across + bx) * 16;
            float red[16], green[16];
            bvi_bc4_decode_block(block, red);
            bvi_bc4_decode_block(block + 8, green);
            for (uint32_t y = 0; y < 4 && by * 4 + y < height; y++) {
                for (uint32_t x = 0; x < 4 && bx * 4 + x < width; x++) {
                    float *texel = rg + ((size_t)(by * 4 + y) * width + bx * 4 + x) * 2;
                    texel[0] = red[4 * y + x];
                    texel[1] = green[4 * y + x];
                }
            }
        }
    }
}
