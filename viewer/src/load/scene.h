/* Internal: a scene is its plain CPU data plus, once rendered, the GPU objects made from it. */
#ifndef BV_SCENE_H
#define BV_SCENE_H

#include "gpu/context.h"
#include "model/scene_data.h"

typedef struct bvi_gpu_primitive {
    GLuint vertex_array, vertex_buffer, index_buffer;
    bool uploaded;
} bvi_gpu_primitive;

/* Images are uploaded on first use, in the colour space of that use. */

/* One image's textures, each made when first needed. */
/* Each texture holds its mip levels from a first level down (texture_detail.h); a draw that
 * needs finer levels has it made again. */
typedef struct bvi_gpu_image {
    GLuint color[2];                         /* by bvi_color_space */
    int color_first[2];
    GLuint normal[BV_NORMAL_FORMAT_COUNT];   /* as a normal map, by storage format */
    int normal_first[BV_NORMAL_FORMAT_COUNT];
    GLuint toksvig;                          /* R8: |mean normal| per texel and level */
    int toksvig_first;
    bool checked_as_normal_map;              /* its warnings were logged */
} bvi_gpu_image;

struct bv_scene {
    bvi_scene_data data;
    bv_load_report load_report;
    bv_context *context; /* the context its GPU objects live in; NULL before the first render */
    bvi_gpu_primitive *gpu_primitives;        /* data.primitive_count */
    bvi_gpu_image *gpu_images;                /* data.image_count */
    bv_render_stats render_stats; /* of the bv_render in progress: its uploads add to it */
    bool drop_decoded_images;     /* bv_scene_desc's */
    uint32_t max_image_side;
};

/* GPU upload on demand (scene_gpu.c); the context must be current. */
bv_result bvi_scene_bind_context(bv_scene *scene, bv_context *context);
bv_result bvi_scene_primitive_vertex_array(bv_scene *scene, uint32_t primitive, GLuint *out);
/* An image with its pixels, decoded again from its kept bytes if they were dropped. */
bv_result bvi_scene_image_pixels(bv_scene *scene, int image, const bvi_image **out_image);
/* After an upload from the image: drops its pixels when the scene was made to. */
void bvi_scene_image_uploaded(bv_scene *scene, int image);
/* A colour texture holding at least the levels from `first_level` down. */
bv_result bvi_scene_texture(bv_scene *scene, int image, bvi_color_space space, int first_level,
                            GLuint *out);
/* The image as a normal map (scene_normal_maps.c): in `format`, with `toksvig` its map of mean
 * lengths too, with `reference` also as rgb16f (the error view's reference); what is not asked
 * for is 0. Everything missing is made in one pass over the image (bvi_normal_maps_encode).
 * Each texture holds at least the levels from `first_level` down. */
typedef struct bvi_normal_request {
    bv_normal_format format;
    bool toksvig, reference;
    int first_level;
} bvi_normal_request;

typedef struct bvi_normal_textures {
    GLuint normal, toksvig, reference;
} bvi_normal_textures;

bv_result bvi_scene_normal_texture(bv_scene *scene, int image, const bvi_normal_request *request,
                                   bvi_normal_textures *out);
void bvi_scene_release_gpu(bv_scene *scene);

#endif
