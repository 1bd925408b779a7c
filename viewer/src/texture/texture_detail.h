/* Internal: how much of a texture a view can show. A draw samples mip level
 * lambda = log2(rho), rho the longer of the texel-space derivatives per pixel (OpenGL 4.6,
 * 8.14.1); levels finer than the lowest lambda over all its pixels are never read, so they need
 * not be uploaded (nor their storage allocated and cleared, which on llvmpipe costs more than the
 * draw). The estimate is per triangle from its projected corners, made conservative (see
 * texture_detail.c); a test renders with and without it and finds the same pixels. */
#ifndef BV_TEXTURE_DETAIL_H
#define BV_TEXTURE_DETAIL_H

#include "model/scene_data.h"

typedef struct bvi_detail_view {
    const float *view_projection; /* column-major 4x4 */
    int width, height;            /* the viewport in pixels */
} bvi_detail_view;

/* Which triangles the draw rasterizes: all, or the counter-clockwise / clockwise ones in window
 * coordinates (back faces culled: a single-sided material, its winding as placed). */
typedef enum bvi_detail_faces {
    BVI_DETAIL_BOTH_FACES = 0,
    BVI_DETAIL_CCW_FACES,
    BVI_DETAIL_CW_FACES,
} bvi_detail_faces;

/* The finest mip level (0 = full size) that drawing `primitive` with `world` in `view` can sample
 * from a texture of width x height used through `ref`; 0 when any triangle is too close to
 * tell (crossing the eye plane). Triangles that are culled or wholly outside the viewport do not
 * count. Textures sampled without mipmaps always get 0. */
int bvi_texture_finest_level(const bvi_primitive *primitive, const float world[16],
                             bvi_detail_faces faces, const bvi_detail_view *view,
                             const bvi_texture_ref *ref, int width, int height);

#endif
