#include "programs.h"

#include "context.h"
#include "error.h"
#include "shader_sources.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const struct {
    uint32_t feature;
    const char *define;
} feature_defines[] = {
    {BVI_FEATURE_NORMAL_MAP, "#define HAS_NORMAL_MAP 1\n"},
    {BVI_FEATURE_BASE_COLOR_TEXTURE, "#define HAS_BASE_COLOR_TEXTURE 1\n"},
    {BVI_FEATURE_DERIVATIVE_TBN, "#define DERIVATIVE_TBN 1\n"},
    {BVI_FEATURE_NORMAL_RG, "#define NORMAL_FORMAT_RG 1\n"},
    {BVI_FEATURE_NORMAL_OCT, "#define NORMAL_FORMAT_OCT 1\n"},
    {BVI_FEATURE_NORMAL_FLOAT, "#define NORMAL_FORMAT_FLOAT 1\n"},
    {BVI_FEATURE_TOKSVIG, "#define TOKSVIG 1\n"},
};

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

/* `sources`: the stage's pieces after the #version line and the #defines, NULL-terminated. */
static GLuint compile_shader(GLenum stage, const char *version_line, uint32_t features,
                             const char *const *sources, const char *name)
{
    const char *parts[16];
    GLsizei count = 0;
    parts[count++] = version_line;
    for (size_t i = 0; i < sizeof feature_defines / sizeof feature_defines[0]; i++) {
        if (features & feature_defines[i].feature) {
            parts[count++] = feature_defines[i].define;
        }
    }
    for (; *sources; sources++) {
        parts[count++] = *sources;
    }

    GLuint shader = glCreateShader(stage);
    glShaderSource(shader, count, parts, NULL);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048] = "";
        glGetShaderInfoLog(shader, sizeof log, NULL, log);
        bvi_fail(BV_ERROR_GL, "shader %s (features 0x%x) does not compile: %s", name,
                 (unsigned)features, log);
        glDeleteShader(shader);
        return 0;
    }
    return shader;
}

static GLuint link_program(GLuint vertex, GLuint fragment)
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

static void find_uniforms(bvi_program *program)
{
    GLuint id = program->program;
    program->u_model = glGetUniformLocation(id, "u_model");
    program->u_normal_matrix = glGetUniformLocation(id, "u_normal_matrix");
    program->u_view_projection = glGetUniformLocation(id, "u_view_projection");
    program->u_light_direction = glGetUniformLocation(id, "u_light_direction");
    program->u_eye_position = glGetUniformLocation(id, "u_eye_position");
    program->u_light_color = glGetUniformLocation(id, "u_light_color");
    program->u_base_color = glGetUniformLocation(id, "u_base_color");
    program->u_normal_scale = glGetUniformLocation(id, "u_normal_scale");
    program->u_shininess = glGetUniformLocation(id, "u_shininess");
    program->u_ambient = glGetUniformLocation(id, "u_ambient");
    /* Samplers never change unit, so they are set once here rather than per draw. */
    glUseProgram(id);
    glUniform1i(glGetUniformLocation(id, "u_base_color_texture"), BVI_UNIT_BASE_COLOR);
    glUniform1i(glGetUniformLocation(id, "u_normal_texture"), BVI_UNIT_NORMAL);
    glUniform1i(glGetUniformLocation(id, "u_toksvig_texture"), BVI_UNIT_TOKSVIG);
    glUseProgram(0);
}

static bv_result build_program(bv_context *context, uint32_t features, bvi_program *out)
{
    const char *version = context->glsl_version_line;
    const char *const vertex_sources[] = {bvi_shader_bump_vert, NULL};
    const char *const fragment_sources[] = {bvi_shader_normal_decode_glsl, bvi_shader_bump_frag, NULL};
    GLuint vertex = compile_shader(GL_VERTEX_SHADER, version, features, vertex_sources,
                                   "bump.vert");
    if (!vertex) {
        return BV_ERROR_GL;
    }
    GLuint fragment = compile_shader(GL_FRAGMENT_SHADER, version, features, fragment_sources,
                                     "bump.frag");
    if (!fragment) {
        glDeleteShader(vertex);
        return BV_ERROR_GL;
    }
    GLuint program = link_program(vertex, fragment);
    glDeleteShader(vertex);
    glDeleteShader(fragment);
    if (!program) {
        return BV_ERROR_GL;
    }
    *out = (bvi_program){.features = features, .program = program};
    find_uniforms(out);
    bvi_log(context, BV_LOG_INFO, "built shader variant 0x%x%s%s%s%s%s%s%s", (unsigned)features,
            (features & BVI_FEATURE_NORMAL_MAP) ? " normal-map" : "",
            (features & BVI_FEATURE_NORMAL_RG) ? " rg" : "",
            (features & BVI_FEATURE_NORMAL_OCT) ? " oct" : "",
            (features & BVI_FEATURE_NORMAL_FLOAT) ? " float" : "",
            (features & BVI_FEATURE_TOKSVIG) ? " toksvig" : "",
            (features & BVI_FEATURE_BASE_COLOR_TEXTURE) ? " base-color-texture" : "",
            (features & BVI_FEATURE_DERIVATIVE_TBN) ? " derivative-tbn" : "");
    return BV_SUCCESS;
}

bv_result bvi_program_get(bv_context *context, uint32_t features, const bvi_program **out_program)
{
    for (int i = 0; i < context->program_count; i++) {
        if (context->programs[i].features == features) {
            *out_program = &context->programs[i];
            return BV_SUCCESS;
        }
    }
    if (context->program_count == BVI_MAX_PROGRAMS) {
        return bvi_fail(BV_ERROR_GL, "too many shader variants (%d)", BVI_MAX_PROGRAMS);
    }
    bvi_program *program = &context->programs[context->program_count];
    bv_result result = build_program(context, features, program);
    if (result != BV_SUCCESS) {
        return result;
    }
    context->program_count++;
    *out_program = program;
    return BV_SUCCESS;
}

void bvi_programs_destroy(bv_context *context)
{
    for (int i = 0; i < context->program_count; i++) {
        glDeleteProgram(context->programs[i].program);
    }
    context->program_count = 0;
}
