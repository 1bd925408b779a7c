/* A scene image as a normal map: decoded to float vectors once per upload, its mip chain built
 * from renormalized means, encoded in the storage format the view asks for, uploaded. Each
 * (image, format) pair is made once per scene and kept. */
#include "scene.h"

#include "clock.h"
#include "error.h"
#include "normal_formats.h"
#include "normal_upload.h"

#include <time.h>

/* What the source looked like, said once per image: a grey image is a height map given as a
 * normal map by mistake; many texels below the horizon cannot be surface normals. */
static void log_source_problems(const bv_scene *scene, int image, const bvi_normal_source_stats *stats)
{
    if (stats->grey) {
        bvi_log(scene->context, BV_LOG_WARNING,
                "image %d is grey (red = green = blue everywhere): a height map used as a normal "
                "map? It shades as normals (2c - 1) all along (1, 1, 1)", image);
    }
    /* A few texels below the horizon are compression noise (DamagedHelmet's JPEG has 25 of
     * 4 million); a thousandth of the map is a real problem. */
    if (stats->below_horizon > stats->texels / 1000) {
        bvi_log(scene->context, BV_LOG_WARNING,
                "image %d as a normal map: %llu of %llu texels point below the surface (z < 0)",
                image, (unsigned long long)stats->below_horizon, (unsigned long long)stats->texels);
    }
}

/* Whether `texture` (of first level `first`) is missing or too coarse for `first_level`. */
static bool needs_making(GLuint texture, int first, int first_level)
{
    return !texture || first > first_level;
}

/* Every texture asked for that is not there yet, from one float chain: the formats, and with
 * `toksvig` the map of mean lengths. */
static bv_result make_textures(bv_scene *scene, int image, const bv_normal_format *formats,
                               int format_count, bool toksvig, int first_level)
{
    bvi_gpu_image *gpu = &scene->gpu_images[image];
    const bvi_image *source = &scene->data.images[image];
    double started = bvi_now_ms();
    bvi_normal_chain chain;
    bvi_normal_source_stats stats;
    bv_result result = bvi_normal_chain_build(source, 0, &chain, &stats);
    if (result != BV_SUCCESS) {
        return result;
    }
    if (!gpu->checked_as_normal_map) {
        log_source_problems(scene, image, &stats);
        gpu->checked_as_normal_map = true;
    }
    double chained = bvi_now_ms();
    scene->render_stats.texture_prepare_ms += chained - started;
    for (int f = 0; f < format_count && result == BV_SUCCESS; f++) {
        bv_normal_format format = formats[f];
        if (!needs_making(gpu->normal[format], gpu->normal_first[format], first_level)) {
            continue;
        }
        glDeleteTextures(1, &gpu->normal[format]);
        gpu->normal[format] = 0;
        double encode_started = bvi_now_ms();
        bvi_encoded_map map;
        result = bvi_normal_map_encode_from(source, &chain, format, first_level, 0, &map);
        double encoded = bvi_now_ms();
        scene->render_stats.texture_prepare_ms += encoded - encode_started;
        if (result == BV_SUCCESS) {
            scene->render_stats.texture_levels_uploaded += (uint32_t)(map.level_count - map.first_level);
            scene->render_stats.texture_levels_left_out += (uint32_t)map.first_level;
            result = bvi_normal_map_upload(&map, &gpu->normal[format], NULL);
            gpu->normal_first[format] = map.first_level;
            bvi_encoded_map_free(&map);
        }
        bvi_log(scene->context, BV_LOG_INFO,
                "normal map image %d (%dx%d, levels %d to %d) as %s: chain %.1f ms, encode "
                "%.1f ms, upload %.1f ms", image, source->width, source->height,
                gpu->normal_first[format], chain.level_count - 1, bvi_normal_format_name(format),
                chained - started, encoded - encode_started, bvi_now_ms() - encoded);
    }
    if (result == BV_SUCCESS && toksvig &&
        needs_making(gpu->toksvig, gpu->toksvig_first, first_level)) {
        glDeleteTextures(1, &gpu->toksvig);
        gpu->toksvig = 0;
        int first = first_level < chain.level_count ? first_level : chain.level_count - 1;
        result = bvi_toksvig_upload(&chain, first, &gpu->toksvig);
        gpu->toksvig_first = first;
    }
    bvi_normal_chain_free(&chain);
    return result;
}

bv_result bvi_scene_normal_texture(bv_scene *scene, int image, const bvi_normal_request *request,
                                   bvi_normal_textures *out)
{
    bvi_gpu_image *gpu = &scene->gpu_images[image];
    bv_normal_format formats[2] = {request->format, BV_NORMAL_FORMAT_RGB16F};
    int format_count = request->reference ? 2 : 1;
    int first = request->first_level;
    bool missing = request->toksvig && needs_making(gpu->toksvig, gpu->toksvig_first, first);
    for (int f = 0; f < format_count; f++) {
        missing = missing || needs_making(gpu->normal[formats[f]], gpu->normal_first[formats[f]], first);
    }
    if (missing) {
        bv_result result = make_textures(scene, image, formats, format_count, request->toksvig,
                                         first);
        if (result != BV_SUCCESS) {
            return result;
        }
    }
    *out = (bvi_normal_textures){
        .normal = gpu->normal[request->format],
        .toksvig = request->toksvig ? gpu->toksvig : 0,
        .reference = request->reference ? gpu->normal[BV_NORMAL_FORMAT_RGB16F] : 0,
    };
    return BV_SUCCESS;
}
