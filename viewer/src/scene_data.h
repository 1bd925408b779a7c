/* Internal: the plain C scene that loaders produce and the renderer consumes.
 * Everything here is owned by the bvi_scene_data and freed by bvi_scene_data_free. The C++ glue
 * fills and reads these structs too; no C++ type ever appears in them. */
#ifndef BV_SCENE_DATA_H
#define BV_SCENE_DATA_H

#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* An 8-bit image as decoded, top row first. */
typedef struct bvi_image {
    int width, height, channels;
    uint8_t *pixels;
} bvi_image;

typedef enum bvi_wrap {
    BVI_WRAP_REPEAT = 0,
    BVI_WRAP_CLAMP_TO_EDGE,
    BVI_WRAP_MIRRORED_REPEAT,
} bvi_wrap;

/* A material's use of an image: -1 in `image` means no texture. */
typedef struct bvi_texture_ref {
    int image;
    int texcoord;
    bvi_wrap wrap_s, wrap_t;
} bvi_texture_ref;

typedef struct bvi_material {
    float base_color_factor[4]; /* linear */
    bvi_texture_ref base_color_texture; /* sRGB */
    bvi_texture_ref normal_texture;     /* linear, tangent space, RGB = (n + 1) / 2 */
    float normal_scale;
} bvi_material;

/* One triangle list. Attribute arrays hold vertex_count entries; tangents may be NULL. */
typedef struct bvi_primitive {
    uint32_t vertex_count;
    float *positions; /* xyz */
    float *normals;   /* xyz */
    float *tangents;  /* xyzw, w = +1 or -1: bitangent = cross(normal, tangent.xyz) * w */
    bool tangents_generated; /* by us, not from the source: exporters leave them out */
    float *uv0;       /* uv, glTF convention: (0, 0) is the image's first (top-left) texel */
    uint32_t index_count;
    uint32_t *indices;
    int material;
    float bounds_min[3], bounds_max[3]; /* object space */
} bvi_primitive;

typedef struct bvi_draw {
    uint32_t primitive;
    float world[16]; /* column-major */
} bvi_draw;

typedef struct bvi_scene_data {
    bvi_primitive *primitives;
    uint32_t primitive_count;
    bvi_material *materials;
    uint32_t material_count;
    bvi_image *images;
    uint32_t image_count;
    bvi_draw *draws;
    uint32_t draw_count;
} bvi_scene_data;

void bvi_scene_data_free(bvi_scene_data *data);
/* Recomputes a primitive's object-space bounds from its positions. */
void bvi_primitive_compute_bounds(bvi_primitive *primitive);
/* The default material of glTF (section 3.9.6): white, no textures. */
bvi_material bvi_material_default(void);

#ifdef __cplusplus
}
#endif

#endif
