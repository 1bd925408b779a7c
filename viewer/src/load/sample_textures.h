/* Procedural textures of the built-in sample: height fields and the normal maps derived from
 * them, made by our own code so that the sample needs no file. */
#ifndef BV_SAMPLE_TEXTURES_H
#define BV_SAMPLE_TEXTURES_H

#include "bumpview.h"
#include "model/scene_data.h"

/* Tangent-space normal map (RGB8, glTF convention: +X right, +Y up the image) of a height field
 * given in texel units, h[row * width + column]; `wrap_rows` says whether the field tiles
 * vertically (it always tiles horizontally). */
void bvi_normal_map_from_height(const float *height, int width, int rows, bool wrap_rows,
                                uint8_t *rgb);

/* The sample's images, allocated into `out` (RGB8). */
bv_result bvi_sample_brick_textures(int size, bvi_image *out_normal, bvi_image *out_albedo);
bv_result bvi_sample_bump_texture(int width, int height, bvi_image *out_normal);

#endif
