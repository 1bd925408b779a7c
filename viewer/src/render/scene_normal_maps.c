/* A scene image as a normal map: its mip chain built from renormalized means and encoded in the
 * storage formats the view asks for in one pass (bvi_normal_maps_encode), uploaded. Each
 * (image, format) pair is made once per scene and kept. */
#include "scene_gpu.h"

#include "util/clock.h"
#include "util/error.h"
#include "normalmap/normal_formats.h"
#include "gpu/normal_upload.h"


/* What the source looked like, said once per image: a grey image is a height map given as a
 * normal map by mistake; many texels below the horizon cannot be surface normals. */
static void log_source_problems(const bv_scene *scene, int image, const bvi_normal_source_stats *stats)
{
    if (stats->grey) {
        bvi_log(bvi_context_log(scene->gpu->context), BV_LOG_WARNING,
                "image %d is grey (red = green = blue everywhere): a height map used as a normal "
                "map? It shades as normals (2c - 1) all along (1, 1, 1)", image);
    }
    /* A few texels below the horizon are compression noise (DamagedHelmet's JPEG has 25 of
     * 4 million); a thousandth of the map is a real problem. */
    if (stats->below_horizon > stats->texels / 1000) {
        bvi_log(bvi_context_log(scene->gpu->context), BV_LOG_WARNING,
                "image %d as a normal map: %llu of %llu texels point below the surface (z < 0)",
                image, (unsigned long long)stats->below_horizon, (unsigned long long)stats->texels);
    }
}

/* Whether `texture` (of first level `first`) is missing or too coarse for `first_level`. */
static bool needs_making(GLuint texture, int first, int first_level)
{
    return !texture || first > first_level;
}

/* Every texture asked for that is not there yet, in one pass over the image: the formats, and
 * with `toksvig` the map of mean lengths. */
static bv_result make_textures(bv_scene *scene, int image, const bv_normal_format *formats,
                               int format_count, bool toksvig, int first_level)
{
    bvi_gpu_image *gpu = &scene->gpu->images[image];
    const bvi_image *source = NULL;
    bv_result result = bvi_scene_gpu_image_pixels(scene, image, &source);
    if (result != BV_SUCCESS) {
        return result;
    }
    bvi_normal_encode_desc desc = {.first_level = first_level};
    for (int f = 0; f < format_count; f++) {
        if (needs_making(gpu->normal[formats[f]], gpu->normal_first[formats[f]], first_level)) {
            desc.formats[desc.format_count++] = formats[f];
        }
    }
    desc.toksvig = toksvig && needs_making(gpu->toksvig, gpu->toksvig_first, first_level);
    double started = bvi_now_ms();
    bvi_normal_encoded encoded;
    result = bvi_normal_maps_encode(source, &desc, &encoded);
    double made = bvi_now_ms();
    scene->gpu->render_stats.texture_prepare_ms += made - started;
    if (result != BV_SUCCESS) {
        return result;
    }
    if (!gpu->checked_as_normal_map) {
        log_source_problems(scene, image, &encoded.stats);
        gpu->checked_as_normal_map = true;
    }
    bool immutable = bvi_context_caps(scene->gpu->context)->texture_storage;
    for (int f = 0; f < desc.format_count && result == BV_SUCCESS; f++) {
        const bvi_encoded_map *map = &encoded.maps[f];
        bv_normal_format format = desc.formats[f];
        glDeleteTextures(1, &gpu->normal[format]);
        gpu->normal[format] = 0;
        scene->gpu->render_stats.texture_levels_uploaded += (uint32_t)(map->level_count - map->first_level);
        scene->gpu->render_stats.texture_levels_left_out += (uint32_t)map->first_level;
        result = bvi_normal_map_upload(map, immutable, &gpu->normal[format], NULL);
        gpu->normal_first[format] = map->first_level;
        bvi_log(bvi_context_log(scene->gpu->context), BV_LOG_INFO,
                "normal map image %d (%dx%d, levels %d to %d) as %s: made in %.1f ms (with the "
                "other formats of this draw), uploaded in %.1f ms", image, source->width,
                source->height, map->first_level, map->level_count - 1,
                bv_normal_format_name(format), made - started, bvi_now_ms() - made);
    }
    if (result == BV_SUCCESS && desc.toksvig) {
        glDeleteTextures(1, &gpu->toksvig);
        gpu->toksvig = 0;
        result = bvi_toksvig_upload(&encoded.toksvig, immutable, &gpu->toksvig);
        gpu->toksvig_first = encoded.toksvig.first_level;
    }
    bvi_normal_encoded_free(&encoded);
    bvi_scene_image_uploaded(scene, image);
    return result;
}

bv_result bvi_scene_normal_texture(bv_scene *scene, int image, const bvi_normal_request *request,
                                   bvi_normal_textures *out)
{
    bvi_gpu_image *gpu = &scene->gpu->images[image];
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
