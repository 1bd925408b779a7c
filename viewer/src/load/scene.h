/* Internal: a scene is its plain CPU data, as loaded; its GPU objects are a half of their own
 * (gpu/scene_gpu.h). */
#ifndef BV_SCENE_H
#define BV_SCENE_H

#include "model/scene_data.h"
#include "util/log.h"

/* The scene's GPU half (gpu/scene_gpu.h): made by gpu/ on the first render and released through
 * `release_gpu`, which gpu/ sets when it makes it, so that the scene itself knows no GL. */
struct bvi_scene_gpu;

struct bv_scene {
    char *name; /* for messages: the file's path, or "the built-in sample" */
    bvi_scene_data data;
    bv_load_report load_report;
    bool drop_decoded_images; /* bv_scene_desc's */
    bvi_log_sink log;         /* bv_scene_desc's, for the warnings of later poses */
    uint32_t max_image_side;
    struct bvi_scene_gpu *gpu; /* NULL before the first render */
    void (*release_gpu)(struct bvi_scene_gpu *gpu);
};

/* An image with its pixels, decoded again from its kept bytes if they were dropped. */
bv_result bvi_scene_image_pixels(bv_scene *scene, int image, const bvi_image **out_image);
/* After an upload from the image: drops its pixels when the scene was made to. */
void bvi_scene_image_uploaded(bv_scene *scene, int image);

#endif
