/* The CPU side of a shot's texture preparation, on one image file, in one loop so that the
 * figures compare: a normal map through the renderer's direct encoder (normal_direct.c) against
 * the float chain and its encoder (what the renderer did before), both rgb8; and the image as a
 * colour texture, sRGB and linear (as metallic-roughness: rg8 through its layout). Medians of
 * RUNS, after one run that pays for fresh memory.
 * usage: texture_prep_bench IMAGE [RUNS] */
#include "bench_util.h"
#include "texture/color_chain.h"
#include "gpu/color_layout.h"
#include "image/image_file.h"
#include "util/large_alloc.h"
#include "normalmap/normal_formats.h"

#include <stdio.h>
#include <stdlib.h>

#define MAX_RUNS 64

static double median(double *samples, int count)
{
    qsort(samples, (size_t)count, sizeof *samples, compare_doubles);
    return samples[count / 2];
}

static double time_direct(const bvi_image *image)
{
    bvi_normal_encode_desc desc = {.formats = {BV_NORMAL_FORMAT_RGB8}, .format_count = 1};
    bvi_normal_encoded encoded;
    double started = now_ms();
    bv_result result = bvi_normal_maps_encode(image, &desc, &encoded);
    double ms = now_ms() - started;
    if (result == BV_SUCCESS) {
        bvi_normal_encoded_free(&encoded);
    }
    return ms;
}

static double time_float_chain(const bvi_image *image)
{
    bvi_normal_chain chain;
    bvi_encoded_map map;
    double started = now_ms();
    bv_result result = bvi_normal_chain_build(image, 0, &chain, NULL);
    if (result == BV_SUCCESS) {
        result = bvi_normal_map_encode(image, &chain, BV_NORMAL_FORMAT_RGB8, 0, &map);
        bvi_normal_chain_free(&chain);
    }
    double ms = now_ms() - started;
    if (result == BV_SUCCESS) {
        bvi_encoded_map_free(&map);
    }
    return ms;
}

/* The layout's copy (if any) and the chain, as bvi_scene_texture makes them. */
static double time_color(const bvi_image *image, bvi_color_space space)
{
    bvi_color_layout layout;
    bvi_color_layout_choose(image, space, &layout);
    double started = now_ms();
    bvi_image stored = *image;
    bv_result result = layout.copy ? bvi_color_layout_extract(image, &layout, &stored) : BV_SUCCESS;
    bvi_color_chain chain;
    if (result == BV_SUCCESS && bvi_color_chain_build(&stored, space == BVI_SRGB, 0, &chain) == BV_SUCCESS) {
        bvi_color_chain_free(&chain);
    }
    double ms = now_ms() - started;
    if (layout.copy) {
        bvi_large_free(stored.pixels);
    }
    return ms;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: texture_prep_bench IMAGE [RUNS]\n");
        return 2;
    }
    int runs = argc > 2 ? atoi(argv[2]) : 7;
    runs = runs < 1 ? 1 : runs > MAX_RUNS ? MAX_RUNS : runs;
    bvi_image image = {0};
    if (bvi_image_read_file(argv[1], &image) != BV_SUCCESS) {
        fprintf(stderr, "texture_prep_bench: %s\n", bv_last_error());
        return 1;
    }
    image.uses = BVI_USE_LINEAR | BVI_USE_METALLIC_ROUGHNESS;
    double direct[MAX_RUNS], chain[MAX_RUNS], srgb[MAX_RUNS], linear[MAX_RUNS];
    time_direct(&image); /* the first run of each pays for fresh memory */
    time_float_chain(&image);
    for (int i = 0; i < runs; i++) {
        direct[i] = time_direct(&image);
        chain[i] = time_float_chain(&image);
        srgb[i] = time_color(&image, BVI_SRGB);
        linear[i] = time_color(&image, BVI_LINEAR);
    }
    double d = median(direct, runs), c = median(chain, runs);
    printf("%s (%dx%d, %d channels), medians of %d runs\n", argv[1], image.width, image.height,
           image.channels, runs);
    printf("  normal map, rgb8: direct %.1f ms, float chain + encode %.1f ms (%.2f of it)\n", d, c,
           d / c);
    printf("  colour texture: sRGB %.1f ms, metallic-roughness (rg8) %.1f ms\n", median(srgb, runs),
           median(linear, runs));
    bvi_large_free(image.pixels);
    return 0;
}
