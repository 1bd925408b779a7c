/* GPU upload of a scene, on demand: a primitive when it is first drawn, an image when a drawn
 * material first samples it, in the colour space of that use. */
#include "scene_gpu.h"

#include "util/clock.h"
#include "texture/color_chain.h"
#include "gpu/color_layout.h"
#include "util/error.h"
#include "image/image_codec.h"
#include "util/large_alloc.h"
#include "gpu/texture_upload.h"

#include <stdlib.h>
#include <string.h>

static void release(bvi_scene_gpu *gpu);

bv_result bvi_scene_gpu_begin(bv_scene *scene, bv_context *context, bvi_scene_gpu **out_gpu)
{
    bvi_scene_gpu *gpu = scene->gpu;
    if (gpu && gpu->context != context) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT,
                        "a scene renders in the context it was first rendered in");
    }
    if (!gpu) {
        const bvi_scene_data *data = &scene->data;
        gpu = calloc(1, sizeof *gpu);
        if (gpu) {
            gpu->primitives = calloc(data->primitive_count ? data->primitive_count : 1,
                                     sizeof *gpu->primitives);
            gpu->images = calloc(data->image_count ? data->image_count : 1, sizeof *gpu->images);
        }
        if (!gpu || !gpu->primitives || !gpu->images) {
            release(gpu);
            return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "scene upload: out of memory");
        }
        gpu->context = context;
        gpu->primitive_count = data->primitive_count;
        gpu->image_count = data->image_count;
        scene->gpu = gpu;
        scene->release_gpu = release;
    }
    gpu->render_stats = (bv_render_stats){0};
    *out_gpu = gpu;
    return BV_SUCCESS;
}

/* One buffer holds the attribute arrays back to back: positions, normals, tangents, uv0, uv1,
 * colours. */
static void upload_primitive(const bvi_primitive *p, bvi_gpu_primitive *gpu)
{
    size_t n = p->vertex_count;
    struct {
        const float *data;
        int components;
        GLuint location;
    } attributes[] = {
        {p->positions, 3, BVI_ATTRIBUTE_POSITION},
        {p->normals, 3, BVI_ATTRIBUTE_NORMAL},
        {p->tangents, 4, BVI_ATTRIBUTE_TANGENT},
        {p->uv0, 2, BVI_ATTRIBUTE_UV0},
        {p->uv1, 2, BVI_ATTRIBUTE_UV1},
        {p->colors, 4, BVI_ATTRIBUTE_COLOR},
    };
    size_t total = 0;
    for (size_t i = 0; i < sizeof attributes / sizeof attributes[0]; i++) {
        total += attributes[i].data ? n * attributes[i].components * sizeof(float) : 0;
    }

    glGenVertexArrays(1, &gpu->vertex_array);
    glBindVertexArray(gpu->vertex_array);
    glGenBuffers(1, &gpu->vertex_buffer);
    glBindBuffer(GL_ARRAY_BUFFER, gpu->vertex_buffer);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)total, NULL, GL_STATIC_DRAW);
    size_t offset = 0;
    for (size_t i = 0; i < sizeof attributes / sizeof attributes[0]; i++) {
        if (!attributes[i].data) {
            continue; /* the renderer sets a constant value for a missing attribute */
        }
        size_t bytes = n * attributes[i].components * sizeof(float);
        glBufferSubData(GL_ARRAY_BUFFER, (GLintptr)offset, (GLsizeiptr)bytes, attributes[i].data);
        glEnableVertexAttribArray(attributes[i].location);
        glVertexAttribPointer(attributes[i].location, attributes[i].components, GL_FLOAT, GL_FALSE,
                              0, (const void *)(uintptr_t)offset);
        offset += bytes;
    }
    glGenBuffers(1, &gpu->index_buffer);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu->index_buffer);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(p->index_count * sizeof(uint32_t)),
                 p->indices, GL_STATIC_DRAW);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    gpu->uploaded = true;
}

bv_result bvi_scene_primitive_vertex_array(bv_scene *scene, uint32_t primitive, GLuint *out)
{
    bvi_gpu_primitive *gpu = &scene->gpu->primitives[primitive];
    const bvi_primitive *p = &scene->data.primitives[primitive];
    if (gpu->uploaded && gpu->revision != p->revision) { /* posed again (bv_scene_pose) */
        glDeleteVertexArrays(1, &gpu->vertex_array);
        glDeleteBuffers(1, &gpu->vertex_buffer);
        glDeleteBuffers(1, &gpu->index_buffer);
        gpu->uploaded = false;
    }
    if (!gpu->uploaded) {
        upload_primitive(p, gpu);
        gpu->revision = p->revision;
        GLenum error = glGetError();
        if (error != GL_NO_ERROR) {
            return bvi_fail(BV_ERROR_GL, "upload of primitive %u failed (GL error 0x%x)",
                            primitive, error);
        }
    }
    *out = gpu->vertex_array;
    return BV_SUCCESS;
}

bv_result bvi_scene_gpu_image_pixels(bv_scene *scene, int image, const bvi_image **out_image)
{
    double started = bvi_now_ms();
    bv_result result = bvi_scene_image_pixels(scene, image, out_image);
    scene->gpu->render_stats.texture_prepare_ms += bvi_now_ms() - started;
    return result;
}

/* Colour data (base colour, emissive, occlusion, metallic-roughness): its mip chain is made on
 * the CPU (color_chain.h), so that a texture starting at any level has the same bytes there.
 * Normal maps go through bvi_scene_normal_texture instead. */
/* The chain of `image` as `layout` stores it, uploaded into *texture (made here). */
static bv_result upload_chain(bv_scene *scene, const bvi_image *image, const bvi_color_layout *layout,
                              bool srgb, int first_level, GLuint *texture, int *out_first)
{
    double started = bvi_now_ms();
    bvi_image stored = {0};
    bv_result result = layout->copy ? bvi_color_layout_extract(image, layout, &stored) : BV_SUCCESS;
    bvi_color_chain chain;
    if (result == BV_SUCCESS) {
        result = bvi_color_chain_build(layout->copy ? &stored : image, srgb, first_level, &chain);
    }
    scene->gpu->render_stats.texture_prepare_ms += bvi_now_ms() - started;
    if (result != BV_SUCCESS) {
        bvi_large_free(stored.pixels);
        return result;
    }
    scene->gpu->render_stats.texture_levels_uploaded += (uint32_t)(chain.level_count - chain.first_level);
    scene->gpu->render_stats.texture_levels_left_out += (uint32_t)chain.first_level;
    bvi_encoded_level levels[BVI_MAX_MIP_LEVELS];
    for (int i = 0; i < chain.level_count; i++) {
        const bvi_color_level *level = &chain.levels[i];
        levels[i] = (bvi_encoded_level){
            .width = level->width, .height = level->height, .data = (uint8_t *)level->pixels,
            .bytes = (size_t)level->width * (size_t)level->height * (size_t)layout->channels,
            .borrowed = true};
    }
    glGenTextures(1, texture);
    glBindTexture(GL_TEXTURE_2D, *texture);
    bvi_texture_store_levels(&(bvi_gl_layout){layout->internal, layout->format, GL_UNSIGNED_BYTE},
                             bvi_context_caps(scene->gpu->context)->texture_storage, levels, chain.first_level,
                             chain.level_count);
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, layout->swizzle);
    glBindTexture(GL_TEXTURE_2D, 0);
    *out_first = chain.first_level;
    bvi_color_chain_free(&chain);
    bvi_large_free(stored.pixels);
    return BV_SUCCESS;
}

/* Colour data (base colour, emissive, occlusion, metallic-roughness) in its layout
 * (color_layout.h); its mip chain is made on the CPU (color_chain.h), so that a texture starting
 * at any level has the same bytes there. Normal maps go through bvi_scene_normal_texture. */
bv_result bvi_scene_texture(bv_scene *scene, int image_index, bvi_color_space space,
                            int first_level, GLuint *out)
{
    bvi_gpu_image *gpu = &scene->gpu->images[image_index];
    GLuint *texture = &gpu->color[space];
    if (*texture && gpu->color_first[space] <= first_level) {
        *out = *texture;
        return BV_SUCCESS;
    }
    glDeleteTextures(1, texture); /* too coarse for this draw, or none yet */
    *texture = 0;
    const bvi_image *image = NULL;
    bv_result result = bvi_scene_gpu_image_pixels(scene, image_index, &image);
    if (result != BV_SUCCESS) {
        return result;
    }
    bvi_color_layout layout;
    if (!bvi_color_layout_choose(image, space, &layout)) {
        return bvi_fail(BV_ERROR_UNSUPPORTED, "image %d has %d channels", image_index,
                        image->channels);
    }
    double started = bvi_now_ms();
    double prepared = scene->gpu->render_stats.texture_prepare_ms;
    result = upload_chain(scene, image, &layout, space == BVI_SRGB, first_level, texture,
                          &gpu->color_first[space]);
    if (result != BV_SUCCESS) {
        return result;
    }
    double made = scene->gpu->render_stats.texture_prepare_ms - prepared;
    bvi_log(bvi_context_log(scene->gpu->context), BV_LOG_INFO,
            "colour image %d (%dx%d, %d channels%s) as %s, levels %d to %d: made in %.1f ms, "
            "uploaded in %.1f ms", image_index, image->width, image->height, image->channels,
            space == BVI_SRGB ? ", sRGB" : "", bvi_color_layout_name(&layout),
            gpu->color_first[space], bvi_mip_level_count(image->width, image->height) - 1, made,
            bvi_now_ms() - started - made);
    bvi_scene_image_uploaded(scene, image_index);
    GLenum error = glGetError();
    if (error != GL_NO_ERROR) {
        return bvi_fail(BV_ERROR_GL, "upload of image %d (%dx%d) failed (GL error 0x%x)",
                        image_index, image->width, image->height, error);
    }
    *out = *texture;
    return BV_SUCCESS;
}

static void release(bvi_scene_gpu *gpu)
{
    if (gpu && gpu->context && bvi_context_make_current(gpu->context) == BV_SUCCESS) {
        for (uint32_t i = 0; i < gpu->primitive_count; i++) {
            bvi_gpu_primitive *primitive = &gpu->primitives[i];
            if (primitive->uploaded) {
                glDeleteVertexArrays(1, &primitive->vertex_array);
                glDeleteBuffers(1, &primitive->vertex_buffer);
                glDeleteBuffers(1, &primitive->index_buffer);
            }
        }
        for (uint32_t i = 0; i < gpu->image_count; i++) {
            bvi_gpu_image *image = &gpu->images[i];
            glDeleteTextures(2, image->color);
            glDeleteTextures(BV_NORMAL_FORMAT_COUNT, image->normal);
            glDeleteTextures(1, &image->toksvig);
        }
    }
    if (gpu) {
        free(gpu->primitives);
        free(gpu->images);
    }
    free(gpu);
}
