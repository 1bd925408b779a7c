#include "programs.h"

#include "util/error.h"
#include "shader_sources.h"

#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const struct {
    uint64_t feature;
    const char *define;
} feature_defines[] = {
    {BVI_FEATURE_NORMAL_MAP, "#define HAS_NORMAL_MAP 1\n"},
    {BVI_FEATURE_BASE_COLOR_TEXTURE, "#define HAS_BASE_COLOR_TEXTURE 1\n"},
    {BVI_FEATURE_DERIVATIVE_TBN, "#define DERIVATIVE_TBN 1\n"},
    {BVI_FEATURE_NORMAL_RG, "#define NORMAL_FORMAT_RG 1\n"},
    {BVI_FEATURE_NORMAL_OCT, "#define NORMAL_FORMAT_OCT 1\n"},
    {BVI_FEATURE_NORMAL_FLOAT, "#define NORMAL_FORMAT_FLOAT 1\n"},
    {BVI_FEATURE_TOKSVIG, "#define TOKSVIG 1\n"},
    {BVI_FEATURE_METALLIC_ROUGHNESS_TEXTURE, "#define HAS_METALLIC_ROUGHNESS_TEXTURE 1\n"},
    {BVI_FEATURE_OCCLUSION_TEXTURE, "#define HAS_OCCLUSION_TEXTURE 1\n"},
    {BVI_FEATURE_EMISSIVE_TEXTURE, "#define HAS_EMISSIVE_TEXTURE 1\n"},
    {BVI_FEATURE_VERTEX_COLOR, "#define HAS_VERTEX_COLOR 1\n"},
    {BVI_FEATURE_UV1, "#define HAS_UV1 1\n"},
    {BVI_FEATURE_TEXTURE_TRANSFORM, "#define HAS_TEXTURE_TRANSFORM 1\n"},
    {BVI_FEATURE_ALPHA_MASK, "#define ALPHA_MASK 1\n"},
    {BVI_FEATURE_ALPHA_BLEND, "#define ALPHA_BLEND 1\n"},
    {BVI_FEATURE_UNLIT, "#define UNLIT 1\n"},
    {BVI_FEATURE_DOUBLE_SIDED, "#define DOUBLE_SIDED 1\n"},
    {BVI_FEATURE_SHADING_PBR, "#define SHADING_PBR 1\n"},
    {BVI_FEATURE_TONE_MAP_ACES, "#define TONE_MAP_ACES 1\n"},
    {BVI_FEATURE_TONE_MAP_NONE, "#define TONE_MAP_NONE 1\n"},
    {BVI_FEATURE_TONE_MAP_AGX, "#define TONE_MAP_AGX 1\n"},
    {BVI_FEATURE_ENVIRONMENT, "#define ENVIRONMENT 1\n"},
    /* The light-path layers. */
    {BVI_FEATURE_TRANSMISSION, "#define TRANSMISSION 1\n"},
    {BVI_FEATURE_VOLUME, "#define VOLUME 1\n"},
    {BVI_FEATURE_DISPERSION, "#define DISPERSION 1\n"},
    {BVI_FEATURE_IRIDESCENCE, "#define IRIDESCENCE 1\n"},
    {BVI_FEATURE_ANISOTROPY, "#define ANISOTROPY 1\n"},
    {BVI_FEATURE_TRANSMISSION_TEXTURE, "#define HAS_TRANSMISSION_TEXTURE 1\n"},
    {BVI_FEATURE_THICKNESS_TEXTURE, "#define HAS_THICKNESS_TEXTURE 1\n"},
    {BVI_FEATURE_IRIDESCENCE_TEXTURE, "#define HAS_IRIDESCENCE_TEXTURE 1\n"},
    {BVI_FEATURE_IRIDESCENCE_THICKNESS_TEXTURE, "#define HAS_IRIDESCENCE_THICKNESS_TEXTURE 1\n"},
    {BVI_FEATURE_ANISOTROPY_TEXTURE, "#define HAS_ANISOTROPY_TEXTURE 1\n"},
    {BVI_FEATURE_LINEAR_OUTPUT, "#define LINEAR_OUTPUT 1\n"},
    {BVI_FEATURE_IOR, "#define MATERIAL_IOR 1\n"},
    {BVI_FEATURE_SPECULAR, "#define MATERIAL_SPECULAR 1\n"},
    {BVI_FEATURE_SPECULAR_TEXTURE, "#define HAS_SPECULAR_TEXTURE 1\n"},
    {BVI_FEATURE_SPECULAR_COLOR_TEXTURE, "#define HAS_SPECULAR_COLOR_TEXTURE 1\n"},
    {BVI_FEATURE_CLEARCOAT, "#define MATERIAL_CLEARCOAT 1\n"},
    {BVI_FEATURE_CLEARCOAT_TEXTURE, "#define HAS_CLEARCOAT_TEXTURE 1\n"},
    {BVI_FEATURE_CLEARCOAT_ROUGHNESS_TEXTURE, "#define HAS_CLEARCOAT_ROUGHNESS_TEXTURE 1\n"},
    {BVI_FEATURE_CLEARCOAT_NORMAL_MAP, "#define HAS_CLEARCOAT_NORMAL_MAP 1\n"},
    {BVI_FEATURE_SHEEN, "#define MATERIAL_SHEEN 1\n"},
    {BVI_FEATURE_SHEEN_COLOR_TEXTURE, "#define HAS_SHEEN_COLOR_TEXTURE 1\n"},
    {BVI_FEATURE_SHEEN_ROUGHNESS_TEXTURE, "#define HAS_SHEEN_ROUGHNESS_TEXTURE 1\n"},
    {BVI_FEATURE_SKIN, "#define SKIN 1\n"},
    {BVI_FEATURE_MORPH, "#define MORPH 1\n"},
};

/* By bv_debug_view; lit needs none. */
static const char *const view_defines[BV_VIEW_COUNT] = {
    [BV_VIEW_NORMAL] = "#define VIEW_NORMAL 1\n",
    [BV_VIEW_TANGENT] = "#define VIEW_TANGENT 1\n",
    [BV_VIEW_BITANGENT] = "#define VIEW_BITANGENT 1\n",
    [BV_VIEW_UV0] = "#define VIEW_UV0 1\n",
    [BV_VIEW_NORMAL_TEXEL] = "#define VIEW_NORMAL_TEXEL 1\n",
    [BV_VIEW_TANGENT_NORMAL] = "#define VIEW_TANGENT_NORMAL 1\n",
    [BV_VIEW_ERROR] = "#define VIEW_ERROR 1\n",
    [BV_VIEW_ANISOTROPY] = "#define VIEW_ANISOTROPY 1\n",
};

const char *bvi_normal_format_define(bv_normal_format format)
{
    uint64_t feature = bvi_normal_format_feature(format);
    for (size_t i = 0; feature && i < sizeof feature_defines / sizeof feature_defines[0]; i++) {
        if (feature_defines[i].feature == feature) {
            return feature_defines[i].define;
        }
    }
    return "";
}

uint32_t bvi_normal_format_feature(bv_normal_format format)
{
    switch (format) {
    case BV_NORMAL_FORMAT_RG8:
    case BV_NORMAL_FORMAT_BC5:
    case BV_NORMAL_FORMAT_BC5_DRIVER: return BVI_FEATURE_NORMAL_RG;
    case BV_NORMAL_FORMAT_OCT8: return BVI_FEATURE_NORMAL_OCT;
    case BV_NORMAL_FORMAT_RGB16F: return BVI_FEATURE_NORMAL_FLOAT;
    default: return 0;
    }
}

/* A stage's source: the #version line, the features' #defines, then `sources` (NULL-terminated).
 * Returns the number of parts. */
static GLsizei collect_parts(const char *version_line, uint64_t features,
                             const char *const *sources, const char *parts[64])
{
    GLsizei count = 0;
    parts[count++] = version_line;
    for (size_t i = 0; i < sizeof feature_defines / sizeof feature_defines[0]; i++) {
        if (features & feature_defines[i].feature) {
            parts[count++] = feature_defines[i].define;
        }
    }
    const char *view = view_defines[(features & BVI_FEATURE_VIEW_MASK) >> BVI_FEATURE_VIEW_SHIFT];
    if (view) {
        parts[count++] = view;
    }
    for (; *sources; sources++) {
        parts[count++] = *sources;
    }
    return count;
}

GLuint bvi_shader_compile(GLenum stage, const char *const *parts, GLsizei count, const char *name)
{
    GLuint shader = glCreateShader(stage);
    glShaderSource(shader, count, parts, NULL);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048] = "";
        glGetShaderInfoLog(shader, sizeof log, NULL, log);
        bvi_fail(BV_ERROR_GL, "shader %s does not compile: %s", name, log);
        glDeleteShader(shader);
        return 0;
    }
    return shader;
}

bv_result bvi_program_build(const char *const *vertex_parts, GLsizei vertex_count,
                            const char *const *fragment_parts, GLsizei fragment_count,
                            const char *name, GLuint *out_program)
{
    char label[160];
    snprintf(label, sizeof label, "%s (vertex)", name);
    GLuint vertex = bvi_shader_compile(GL_VERTEX_SHADER, vertex_parts, vertex_count, label);
    if (!vertex) {
        return BV_ERROR_GL;
    }
    snprintf(label, sizeof label, "%s (fragment)", name);
    GLuint fragment = bvi_shader_compile(GL_FRAGMENT_SHADER, fragment_parts, fragment_count, label);
    if (!fragment) {
        glDeleteShader(vertex);
        return BV_ERROR_GL;
    }
    GLuint program = bvi_program_link(vertex, fragment);
    glDeleteShader(vertex);
    glDeleteShader(fragment);
    if (!program) {
        return BV_ERROR_GL; /* bvi_program_link said why */
    }
    *out_program = program;
    return BV_SUCCESS;
}

GLuint bvi_program_link(GLuint vertex, GLuint fragment)
{
    GLuint program = glCreateProgram();
    glAttachShader(program, vertex);
    glAttachShader(program, fragment);
    glLinkProgram(program);
    glDetachShader(program, vertex);
    glDetachShader(program, fragment);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048] = "";
        glGetProgramInfoLog(program, sizeof log, NULL, log);
        bvi_fail(BV_ERROR_GL, "shader program does not link: %s", log);
        glDeleteProgram(program);
        return 0;
    }
    return program;
}

/* Every uniform a variant may have, found by name (-1 where the variant lacks it). */
#define LOCATION(name) {#name, offsetof(bvi_program, name)}
static const struct {
    const char *name;
    size_t offset;
} uniform_locations[] = {
    LOCATION(u_model), LOCATION(u_normal_matrix), LOCATION(u_view_projection),
    LOCATION(u_eye_position), LOCATION(u_base_color), LOCATION(u_metallic),
    LOCATION(u_roughness), LOCATION(u_normal_scale), LOCATION(u_occlusion_strength),
    LOCATION(u_emissive), LOCATION(u_alpha_cutoff), LOCATION(u_shininess),
    LOCATION(u_ambient), LOCATION(u_exposure), LOCATION(u_error_scale),
    LOCATION(u_green_sign), LOCATION(u_uv_set), LOCATION(u_uv_transform),
    LOCATION(u_light_count), LOCATION(u_light_type), LOCATION(u_light_position),
    LOCATION(u_light_direction), LOCATION(u_light_radiance), LOCATION(u_light_range),
    LOCATION(u_light_cone), LOCATION(u_environment_specular_lod), LOCATION(u_environment_sheen_lod),
    LOCATION(u_environment_sh), LOCATION(u_environment_intensity), LOCATION(u_environment_rotation),
    LOCATION(u_transmission_factor), LOCATION(u_transmission_levels), LOCATION(u_thickness_factor),
    LOCATION(u_attenuation_color), LOCATION(u_attenuation_distance), LOCATION(u_dispersion),
    LOCATION(u_iridescence_factor), LOCATION(u_iridescence_ior), LOCATION(u_iridescence_thickness),
    LOCATION(u_anisotropy_strength), LOCATION(u_anisotropy_rotation), LOCATION(u_ior),
    LOCATION(u_specular_factor), LOCATION(u_specular_color_factor), LOCATION(u_clearcoat_factor),
    LOCATION(u_clearcoat_roughness), LOCATION(u_clearcoat_normal_scale), LOCATION(u_sheen_color),
    LOCATION(u_sheen_roughness), LOCATION(u_morph_weights), LOCATION(u_morph_target_count),
    LOCATION(u_morph_vertex_count),
};
#undef LOCATION

/* Samplers never change unit, so they are set once per program rather than per draw. */
static const struct {
    const char *name;
    int unit;
} sampler_units[] = {
    {"u_base_color_texture", BVI_UNIT_BASE_COLOR},
    {"u_normal_texture", BVI_UNIT_NORMAL},
    {"u_toksvig_texture", BVI_UNIT_TOKSVIG},
    {"u_metallic_roughness_texture", BVI_UNIT_METALLIC_ROUGHNESS},
    {"u_occlusion_texture", BVI_UNIT_OCCLUSION},
    {"u_emissive_texture", BVI_UNIT_EMISSIVE},
    {"u_reference_normal_texture", BVI_UNIT_REFERENCE_NORMAL},
    {"u_brdf_lut", BVI_UNIT_BRDF_LUT},
    {"u_environment_specular", BVI_UNIT_ENVIRONMENT_SPECULAR},
    {"u_environment_sheen", BVI_UNIT_ENVIRONMENT_SHEEN},
    {"u_transmission_texture", BVI_UNIT_TRANSMISSION},
    {"u_thickness_texture", BVI_UNIT_THICKNESS},
    {"u_iridescence_texture", BVI_UNIT_IRIDESCENCE},
    {"u_iridescence_thickness_texture", BVI_UNIT_IRIDESCENCE_THICKNESS},
    {"u_anisotropy_texture", BVI_UNIT_ANISOTROPY},
    {"u_transmission_framebuffer", BVI_UNIT_TRANSMISSION_FRAMEBUFFER},
    {"u_specular_texture", BVI_UNIT_SPECULAR},
    {"u_specular_color_texture", BVI_UNIT_SPECULAR_COLOR},
    {"u_clearcoat_texture", BVI_UNIT_CLEARCOAT},
    {"u_clearcoat_roughness_texture", BVI_UNIT_CLEARCOAT_ROUGHNESS},
    {"u_clearcoat_normal_texture", BVI_UNIT_CLEARCOAT_NORMAL},
    {"u_sheen_color_texture", BVI_UNIT_SHEEN_COLOR},
    {"u_sheen_roughness_texture", BVI_UNIT_SHEEN_ROUGHNESS},
    {"u_joints", BVI_UNIT_JOINTS},
    {"u_morph_targets", BVI_UNIT_MORPH_TARGETS},
};

static void find_uniforms(bvi_program *program)
{
    GLuint id = program->program;
    for (size_t i = 0; i < sizeof uniform_locations / sizeof uniform_locations[0]; i++) {
        *(GLint *)((char *)program + uniform_locations[i].offset) =
            glGetUniformLocation(id, uniform_locations[i].name);
    }
    glUseProgram(id);
    for (size_t i = 0; i < sizeof sampler_units / sizeof sampler_units[0]; i++) {
        glUniform1i(glGetUniformLocation(id, sampler_units[i].name), sampler_units[i].unit);
    }
    glUseProgram(0);
}

/* --verbose lists each variant with its features by name. */
static void log_variant(const bvi_log_sink *log, uint64_t features)
{
    char names[512] = "";
    size_t used = 0;
    for (size_t i = 0; i < sizeof feature_defines / sizeof feature_defines[0]; i++) {
        if (features & feature_defines[i].feature) {
            /* "#define NAME 1\n" -> " NAME" */
            const char *name = feature_defines[i].define + strlen("#define ");
            int length = (int)(strchr(name, ' ') - name);
            used += (size_t)snprintf(names + used, sizeof names - used, " %.*s", length, name);
            used = used < sizeof names ? used : sizeof names - 1;
        }
    }
    int view = (int)((features & BVI_FEATURE_VIEW_MASK) >> BVI_FEATURE_VIEW_SHIFT);
    bvi_log(log, BV_LOG_INFO, "built shader variant 0x%llx:%s%s%s", (unsigned long long)features, names,
            view ? " view " : "", view ? bv_debug_view_name((bv_debug_view)view) : "");
}

static bv_result build_program(const bvi_program_cache *cache, uint64_t features, bvi_program *out)
{
    const char *version = cache->glsl_version_line;
    const char *const vertex_sources[] = {bvi_shader_bump_vert, NULL};
    const char *const fragment_sources[] = {bvi_shader_normal_decode_glsl, bvi_shader_surface_frame_glsl,
                                            bvi_shader_ibl_glsl, bvi_shader_pbr_glsl,
                                            bvi_shader_layers_coat_glsl, bvi_shader_layers_lightpath_glsl,
                                            bvi_shader_tone_map_glsl, bvi_shader_bump_frag, NULL};
    const char *vertex_parts[64], *fragment_parts[64];
    GLsizei vertex_count = collect_parts(version, features, vertex_sources, vertex_parts);
    GLsizei fragment_count = collect_parts(version, features, fragment_sources, fragment_parts);
    char name[64];
    snprintf(name, sizeof name, "bump (features 0x%llx)", (unsigned long long)features);
    GLuint program = 0;
    bv_result result = bvi_program_build(vertex_parts, vertex_count, fragment_parts, fragment_count,
                                         name, &program);
    if (result != BV_SUCCESS) {
        return result;
    }
    *out = (bvi_program){.features = features, .program = program};
    find_uniforms(out);
    log_variant(&cache->log, features);
    return BV_SUCCESS;
}

bv_result bvi_program_get(bvi_program_cache *cache, uint64_t features,
                          const bvi_program **out_program)
{
    for (int i = 0; i < cache->program_count; i++) {
        if (cache->programs[i].features == features) {
            *out_program = &cache->programs[i];
            return BV_SUCCESS;
        }
    }
    if (cache->program_count == BVI_MAX_PROGRAMS) {
        return bvi_fail(BV_ERROR_GL, "too many shader variants (%d)", BVI_MAX_PROGRAMS);
    }
    bvi_program *program = &cache->programs[cache->program_count];
    bv_result result = build_program(cache, features, program);
    if (result != BV_SUCCESS) {
        return result;
    }
    cache->program_count++;
    *out_program = program;
    return BV_SUCCESS;
}

void bvi_program_cache_release(bvi_program_cache *cache)
{
    for (int i = 0; i < cache->program_count; i++) {
        glDeleteProgram(cache->programs[i].program);
    }
    cache->program_count = 0;
    glDeleteProgram(cache->resolve_program);
    glDeleteVertexArrays(1, &cache->resolve_vertex_array);
    cache->resolve_program = cache->resolve_vertex_array = 0;
}
