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

/* Whether the vertex shader can skin and morph every primitive: OpenGL 4.0 (RGB32F buffer
 * textures), at most BVI_GPU_MAX_INFLUENCES joints per vertex and BVI_GPU_MAX_MORPH_TARGETS
 * targets, and buffer textures within GL_MAX_TEXTURE_BUFFER_SIZE texels. Else the whole scene is
 * posed on the CPU, as it is with BV_POSE_ON_CPU=1 in the environment (for tests that compare). */
static bool deform_on_gpu(const bv_scene *scene, bv_context *context)
{
    const bvi_scene_data *data = &scene->data;
    const char *forced = getenv("BV_POSE_ON_CPU");
    if (forced && *forced && strcmp(forced, "0") != 0) {
        return false;
    }
    const bvi_gl_caps *caps = bvi_context_caps(context);
    GLint max_texels = 0;
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &max_texels);
    const char *why = caps->gl_major * 10 + caps->gl_minor < 40 ? "it needs OpenGL 4.0" : NULL;
    for (uint32_t s = 0; s < data->skin_count && !why; s++) {
        why = 4.0 * data->skins[s].joint_count > (double)max_texels ? "a skin has more joints than a buffer texture holds" : NULL;
    }
    for (uint32_t i = 0; i < data->primitive_count && !why; i++) {
        const bvi_primitive *p = &data->primitives[i];
        if (p->influence_count > BVI_GPU_MAX_INFLUENCES) {
            why = "a vertex has more than 8 joint influences (two JOINTS_n sets)";
        } else if (p->target_count > BVI_GPU_MAX_MORPH_TARGETS) {
            why = "a mesh has more than 64 morph targets";
        } else if (3.0 * p->target_count * p->vertex_count > (double)max_texels) {
            why = "a mesh's morph deltas exceed GL_MAX_TEXTURE_BUFFER_SIZE";
        }
    }
    if (why && (data->skin_count || data->animation_count)) {
        bvi_log(bvi_context_log(context), BV_LOG_WARNING, "%s: skinned and morphed on the CPU: %s", scene->name, why);
    }
    return !why;
}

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
        scene->data.deform_on_gpu = deform_on_gpu(scene, context);
    }
    gpu->render_stats = (bv_render_stats){0};
    *out_gpu = gpu;
    return BV_SUCCESS;
}

/* The skin influences after the attributes: JOINTS_n as 16-bit integers, WEIGHTS_n as floats,
 * `influence_count` per vertex, each set of 4 an attribute with that stride. */
static void upload_influences(const bvi_primitive *p, size_t offset)
{
    size_t n = p->vertex_count, joint_bytes = n * p->influence_count * sizeof(uint16_t);
    glBufferSubData(GL_ARRAY_BUFFER, (GLintptr)offset, (GLsizeiptr)joint_bytes, p->joints);
    glBufferSubData(GL_ARRAY_BUFFER, (GLintptr)(offset + joint_bytes),
                    (GLsizeiptr)(n * p->influence_count * sizeof(float)), p->weights);
    for (uint32_t set = 0; set < p->influence_count / 4 && set < 2; set++) {
        glEnableVertexAttribArray(BVI_ATTRIBUTE_JOINTS0 + set);
        glVertexAttribIPointer(BVI_ATTRIBUTE_JOINTS0 + set, 4, GL_UNSIGNED_SHORT,
                               (GLsizei)(p->influence_count * sizeof(uint16_t)),
                               (const void *)(uintptr_t)(offset + 4 * set * sizeof(uint16_t)));
        glEnableVertexAttribArray(BVI_ATTRIBUTE_WEIGHTS0 + set);
        glVertexAttribPointer(BVI_ATTRIBUTE_WEIGHTS0 + set, 4, GL_FLOAT, GL_FALSE,
                              (GLsizei)(p->influence_count * sizeof(float)),
                              (const void *)(uintptr_t)(offset + joint_bytes + 4 * set * sizeof(float)));
    }
}

/* One buffer holds the attribute arrays back to back: positions, normals, tangents, uv0, uv1,
 * colours, then the skin influences where the vertex shader skins. When it deforms, the arrays
 * are the rest mesh (the pose kept them when it moved the vertices on the CPU). */
static void upload_primitive(const bvi_primitive *p, bool deform_on_gpu, bvi_gpu_primitive *gpu)
{
    size_t n = p->vertex_count;
    bool rest = deform_on_gpu && p->rest_positions;
    bool influences = deform_on_gpu && p->influence_count && p->joints && p->weights;
    struct {
        const float *data;
        int components;
        GLuint location;
    } attributes[] = {
        {rest ? p->rest_positions : p->positions, 3, BVI_ATTRIBUTE_POSITION},
        {rest ? p->rest_normals : p->normals, 3, BVI_ATTRIBUTE_NORMAL},
        {rest ? p->rest_tangents : p->tangents, 4, BVI_ATTRIBUTE_TANGENT},
        {p->uv0, 2, BVI_ATTRIBUTE_UV0},
        {p->uv1, 2, BVI_ATTRIBUTE_UV1},
        {p->colors, 4, BVI_ATTRIBUTE_COLOR},
    };
    size_t total = 0;
    for (size_t i = 0; i < sizeof attributes / sizeof attributes[0]; i++) {
        total += attributes[i].data ? n * attributes[i].components * sizeof(float) : 0;
    }
    size_t influence_bytes = influences ? n * p->influence_count * (sizeof(uint16_t) + sizeof(float)) : 0;

    glGenVertexArrays(1, &gpu->vertex_array);
    glBindVertexArray(gpu->vertex_array);
    glGenBuffers(1, &gpu->vertex_buffer);
    glBindBuffer(GL_ARRAY_BUFFER, gpu->vertex_buffer);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(total + influence_bytes), NULL, GL_STATIC_DRAW);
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
    if (influences) {
        upload_influences(p, offset);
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
    /* Posed again on the CPU (bv_scene_pose): upload again. The shader's rest mesh stays. */
    if (gpu->uploaded && gpu->revision != p->revision && !scene->data.deform_on_gpu) {
        glDeleteVertexArrays(1, &gpu->vertex_array);
        glDeleteBuffers(1, &gpu->vertex_buffer);
        glDeleteBuffers(1, &gpu->index_buffer);
        gpu->uploaded = false;
    }
    if (!gpu->uploaded) {
        upload_primitive(p, scene->data.deform_on_gpu, gpu);
        scene->gpu->render_stats.primitives_uploaded++;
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

uint64_t bvi_scene_draw_deform_features(const bv_scene *scene, const bvi_draw *draw)
{
    const bvi_primitive *p = &scene->data.primitives[draw->primitive];
    if (!scene->data.deform_on_gpu) {
        return 0;
    }
    return (draw->joint_count && p->influence_count ? BVI_FEATURE_SKIN : 0) |
           (draw->weight_count && p->target_count ? BVI_FEATURE_MORPH : 0);
}

/* A buffer texture over a new buffer of `bytes` (data may be NULL). */
static void make_buffer_texture(GLenum format, const void *data, size_t bytes, GLuint *buffer, GLuint *texture)
{
    glGenBuffers(1, buffer);
    glBindBuffer(GL_TEXTURE_BUFFER, *buffer);
    glBufferData(GL_TEXTURE_BUFFER, (GLsizeiptr)bytes, data, data ? GL_STATIC_DRAW : GL_STREAM_DRAW);
    glGenTextures(1, texture);
    glActiveTexture(GL_TEXTURE0 + BVI_UNIT_UPLOAD);
    glBindTexture(GL_TEXTURE_BUFFER, *texture);
    glTexBuffer(GL_TEXTURE_BUFFER, format, *buffer);
    glBindTexture(GL_TEXTURE_BUFFER, 0);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

/* The primitive's morph deltas as shaders/bump.vert reads them: per target and vertex the
 * POSITION, NORMAL and TANGENT deltas, zero where the target has none and for tangents that
 * MikkTSpace made (the file's deltas apply to the file's tangents only, as on the CPU). */
static bv_result make_morph_texture(const bvi_primitive *p, bvi_gpu_primitive *gpu)
{
    size_t n = p->vertex_count, bytes = (size_t)p->target_count * n * 9 * sizeof(float);
    float *texels = bvi_large_alloc(bytes);
    if (!texels) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "morph targets: out of memory (%zu bytes)", bytes);
    }
    bool tangents = p->tangents && !p->tangents_generated;
    for (uint32_t t = 0; t < p->target_count; t++) {
        const float *deltas[3] = {p->targets[t].positions, p->targets[t].normals,
                                  tangents ? p->targets[t].tangents : NULL};
        for (size_t v = 0; v < n; v++) {
            for (int a = 0; a < 3; a++) {
                float *out = &texels[9 * ((size_t)t * n + v) + 3 * a];
                out[0] = deltas[a] ? deltas[a][3 * v] : 0.0f;
                out[1] = deltas[a] ? deltas[a][3 * v + 1] : 0.0f;
                out[2] = deltas[a] ? deltas[a][3 * v + 2] : 0.0f;
            }
        }
    }
    make_buffer_texture(GL_RGB32F, texels, bytes, &gpu->morph_buffer, &gpu->morph_texture);
    bvi_large_free(texels);
    return BV_SUCCESS;
}

/* The draw's joint matrices into the joint buffer, unless it holds them already: the primitives
 * of one skinned mesh share them, and a buffer respecified while earlier draws still read it
 * makes a driver wait or copy (llvmpipe waits). */
static bv_result hold_joints(bvi_scene_gpu *gpu, const bvi_draw *draw)
{
    size_t bytes = (size_t)draw->joint_count * 16 * sizeof(float);
    if (gpu->joints_held && gpu->joints_held_count == draw->joint_count &&
        memcmp(gpu->joints_held, draw->joint_matrices, bytes) == 0) {
        return BV_SUCCESS;
    }
    float *held = realloc(gpu->joints_held, bytes);
    if (!held) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "joint matrices: out of memory");
    }
    memcpy(held, draw->joint_matrices, bytes);
    gpu->joints_held = held;
    gpu->joints_held_count = draw->joint_count;
    glBindBuffer(GL_TEXTURE_BUFFER, gpu->joint_buffer); /* orphaned: the last draw may still read it */
    glBufferData(GL_TEXTURE_BUFFER, (GLsizeiptr)bytes, draw->joint_matrices, GL_STREAM_DRAW);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    return BV_SUCCESS;
}

bv_result bvi_scene_bind_deform(bv_scene *scene, const bvi_draw *draw, const bvi_program *program)
{
    bvi_scene_gpu *gpu = scene->gpu;
    const bvi_primitive *p = &scene->data.primitives[draw->primitive];
    if (program->features & BVI_FEATURE_SKIN) {
        if (!gpu->joint_texture) {
            make_buffer_texture(GL_RGBA32F, NULL, 0, &gpu->joint_buffer, &gpu->joint_texture);
        }
        bv_result result = hold_joints(gpu, draw);
        if (result != BV_SUCCESS) {
            return result;
        }
        glActiveTexture(GL_TEXTURE0 + BVI_UNIT_JOINTS);
        glBindTexture(GL_TEXTURE_BUFFER, gpu->joint_texture);
        if (p->influence_count < 8) { /* no second set: generic attributes are not VAO state */
            glVertexAttribI4ui(BVI_ATTRIBUTE_JOINTS1, 0, 0, 0, 0);
            glVertexAttrib4f(BVI_ATTRIBUTE_WEIGHTS1, 0.0f, 0.0f, 0.0f, 0.0f);
        }
    }
    if (program->features & BVI_FEATURE_MORPH) {
        bvi_gpu_primitive *primitive = &gpu->primitives[draw->primitive];
        bv_result result = primitive->morph_texture ? BV_SUCCESS : make_morph_texture(p, primitive);
        if (result != BV_SUCCESS) {
            return result;
        }
        glActiveTexture(GL_TEXTURE0 + BVI_UNIT_MORPH_TARGETS);
        glBindTexture(GL_TEXTURE_BUFFER, primitive->morph_texture);
        glUniform1fv(program->u_morph_weights, (GLsizei)p->target_count, draw->morph_weights);
        glUniform1i(program->u_morph_target_count, (GLint)p->target_count);
        glUniform1i(program->u_morph_vertex_count, (GLint)p->vertex_count);
    }
    GLenum error = glGetError();
    return error == GL_NO_ERROR ? BV_SUCCESS
                                : bvi_fail(BV_ERROR_GL, "skinning or morphing draw of primitive %u failed "
                                           "(GL error 0x%x)", draw->primitive, error);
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
            glDeleteTextures(1, &primitive->morph_texture);
            glDeleteBuffers(1, &primitive->morph_buffer);
        }
        glDeleteTextures(1, &gpu->joint_texture);
        glDeleteBuffers(1, &gpu->joint_buffer);
        for (uint32_t i = 0; i < gpu->image_count; i++) {
            bvi_gpu_image *image = &gpu->images[i];
            glDeleteTextures(2, image->color);
            glDeleteTextures(BV_NORMAL_FORMAT_COUNT, image->normal);
            glDeleteTextures(1, &image->toksvig);
        }
    }
    if (gpu) {
        free(gpu->joints_held);
        free(gpu->primitives);
        free(gpu->images);
    }
    free(gpu);
}
