/* Internal: the GPU half of a scene, made on its first render in one context: each primitive's
 * buffers when it is first drawn, each image's textures when a drawn material first samples it.
 * The CPU scene (load/scene.h) holds it as an opaque pointer and releases it through the hook
 * set here. The context must be current for every call. */
#ifndef BV_SCENE_GPU_H
#define BV_SCENE_GPU_H

#include "gpu/context.h"
#include "load/scene.h"

typedef struct bvi_gpu_primitive {
    GLuint vertex_array, vertex_buffer, index_buffer;
    bool uploaded;
    uint32_t revision; /* the primitive's (bvi_primitive.revision) when uploaded */
    GLuint morph_buffer, morph_texture; /* its morph deltas, made on its first morphed draw */
} bvi_gpu_primitive;

/* One image's textures, each made when first needed, in the colour space or storage format of
 * that use. Each texture holds its mip levels from a first level down (texture_detail.h); a draw
 * that needs finer levels has it made again. */
typedef struct bvi_gpu_image {
    GLuint color[2];                         /* by bvi_color_space */
    int color_first[2];
    GLuint normal[BV_NORMAL_FORMAT_COUNT];   /* as a normal map, by storage format */
    int normal_first[BV_NORMAL_FORMAT_COUNT];
    GLuint toksvig;                          /* R8: |mean normal| per texel and level */
    int toksvig_first;
    bool checked_as_normal_map;              /* its warnings were logged */
} bvi_gpu_image;

typedef struct bvi_scene_gpu {
    bv_context *context; /* the context its objects live in */
    uint32_t primitive_count, image_count;
    bvi_gpu_primitive *primitives;
    bvi_gpu_image *images;
    bv_render_stats render_stats; /* of the bv_render in progress: its uploads add to it */
    GLuint joint_buffer, joint_texture; /* the joint matrices of the skinned draw being drawn */
    float *joints_held;   /* what joint_buffer holds: draws of one skin upload it once a frame */
    uint32_t joints_held_count;
} bvi_scene_gpu;

/* The scene's GPU half in `context`, made on the first call; a scene renders in the context it
 * was first rendered in. Its render stats start again at zero. */
bv_result bvi_scene_gpu_begin(bv_scene *scene, bv_context *context, bvi_scene_gpu **out_gpu);
bv_result bvi_scene_primitive_vertex_array(bv_scene *scene, uint32_t primitive, GLuint *out);
/* Skinning and morphing in the vertex shader (bvi_scene_data.deform_on_gpu, decided on the
 * first render): the features a draw adds (BVI_FEATURE_SKIN, BVI_FEATURE_MORPH), and before it
 * is drawn with `program` (its vertex array bound), its joint matrices, morph deltas and weights
 * bound. The vertex buffers then hold the rest mesh, uploaded once: a pose changes only these. */
uint64_t bvi_scene_draw_deform_features(const bv_scene *scene, const bvi_draw *draw);
bv_result bvi_scene_bind_deform(bv_scene *scene, const bvi_draw *draw, const bvi_program *program);

/* bvi_scene_image_pixels, its decoding counted as texture preparation. */
bv_result bvi_scene_gpu_image_pixels(bv_scene *scene, int image, const bvi_image **out_image);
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

#endif
