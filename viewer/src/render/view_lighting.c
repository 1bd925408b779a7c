#include "view_lighting.h"

#include "util/error.h"
#include "util/math3d.h"
#include "environment/environment_data.h"
#include "gpu/shader_sources.h"

#include <math.h>

/* How rough the blurred sky is, as a share of the chain (the Sample Viewer's 0.2). */
#define BLURRED_SKY_ROUGHNESS 0.2f

/* The Sample Viewer's environment rotation: lookups turn by +angle about +Y (gl-matrix's
 * rotateY), so that a rotation given there means the same here. */
static void rotation_about_y(float degrees, float out[9])
{
    float radians = degrees * 3.14159265358979f / 180.0f;
    float c = cosf(radians), s = sinf(radians);
    const float m[9] = {c, 0.0f, -s, 0.0f, 1.0f, 0.0f, s, 0.0f, c};
    for (int i = 0; i < 9; i++) {
        out[i] = m[i];
    }
}

bv_result bvi_view_lighting_begin(bv_context *context, const bv_view_desc *desc,
                                  bvi_view_lighting *out)
{
    *out = (bvi_view_lighting){.environment = desc->environment};
    if (desc->shading != BV_SHADING_PBR) {
        return BV_SUCCESS;
    }
    bvi_lighting_cache *cache = bvi_context_lighting(context);
    bv_result result = bvi_lighting_bind_lut(cache);
    const bv_environment *environment = desc->environment;
    if (result != BV_SUCCESS || !environment) {
        return result;
    }
    result = bvi_lighting_bind_environment(cache, environment);
    out->intensity = desc->environment_intensity > 0.0f ? desc->environment_intensity : 1.0f;
    rotation_about_y(desc->environment_rotation_deg, out->rotation);
    for (int k = 0; k < 9; k++) {
        for (int c = 0; c < 3; c++) {
            out->sh[k][c] = environment->sh[k][c] * out->intensity;
        }
    }
    out->specular_lod = (float)(environment->specular.levels - 1);
    out->sheen_lod = (float)(environment->sheen.levels - 1);
    return result;
}

void bvi_view_lighting_set_uniforms(const bvi_program *p, const bvi_view_lighting *lighting)
{
    glUniform1f(p->u_environment_specular_lod, lighting->specular_lod);
    glUniform1f(p->u_environment_sheen_lod, lighting->sheen_lod);
    glUniform3fv(p->u_environment_sh, 9, &lighting->sh[0][0]);
    glUniform1f(p->u_environment_intensity, lighting->intensity);
    glUniformMatrix3fv(p->u_environment_rotation, 1, GL_FALSE, lighting->rotation);
}

static const char *const tone_map_defines[BV_TONE_MAP_COUNT] = {
    [BV_TONE_MAP_PBR_NEUTRAL] = "",
    [BV_TONE_MAP_ACES] = "#define TONE_MAP_ACES 1\n",
    [BV_TONE_MAP_AGX] = "#define TONE_MAP_AGX 1\n",
    [BV_TONE_MAP_NONE] = "#define TONE_MAP_NONE 1\n",
};

/* The sky's program for the view's tone map, built on first use. */
static bv_result sky_program(bv_context *context, bv_tone_map tone_map, GLuint *out)
{
    bvi_lighting_cache *cache = bvi_context_lighting(context);
    if (!cache->sky_programs[tone_map]) {
        const char *version = bvi_context_caps(context)->glsl_version_line;
        const char *vertex[] = {version, bvi_shader_sky_vert};
        const char *fragment[] = {version, tone_map_defines[tone_map], bvi_shader_tone_map_glsl,
                                  bvi_shader_sky_frag};
        bv_result result = bvi_program_build(vertex, 2, fragment, 4, "sky",
                                             &cache->sky_programs[tone_map]);
        if (result != BV_SUCCESS) {
            return result;
        }
        GLuint program = cache->sky_programs[tone_map];
        glUseProgram(program);
        glUniform1i(glGetUniformLocation(program, "u_environment_specular"),
                    BVI_UNIT_ENVIRONMENT_SPECULAR);
        if (!cache->sky_vertex_array) {
            glGenVertexArrays(1, &cache->sky_vertex_array); /* the triangle comes from gl_VertexID */
        }
    }
    *out = cache->sky_programs[tone_map];
    return BV_SUCCESS;
}

bv_result bvi_view_lighting_draw_sky(bv_context *context, const bvi_view_lighting *lighting,
                                     const bv_view_desc *desc, const float view_projection[16])
{
    float inverse[16];
    if (desc->sky == BV_SKY_NONE || !lighting->environment ||
        !bvi_mat4_inverse(view_projection, inverse)) {
        return BV_SUCCESS;
    }
    GLuint program = 0;
    bv_result result = sky_program(context, desc->tone_map, &program);
    if (result != BV_SUCCESS) {
        return result;
    }
    glUseProgram(program);
    glUniformMatrix4fv(glGetUniformLocation(program, "u_inverse_view_projection"), 1, GL_FALSE, inverse);
    glUniformMatrix3fv(glGetUniformLocation(program, "u_environment_rotation"), 1, GL_FALSE,
                       lighting->rotation);
    glUniform1f(glGetUniformLocation(program, "u_environment_intensity"), lighting->intensity);
    glUniform1f(glGetUniformLocation(program, "u_exposure"), exp2f(desc->exposure_ev));
    float lod = desc->sky == BV_SKY_BLURRED ? BLURRED_SKY_ROUGHNESS * lighting->specular_lod : 0.0f;
    glUniform1f(glGetUniformLocation(program, "u_lod"), lod);
    /* Behind everything: no depth written, so the scene draws over it as over the clear. */
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glBindVertexArray(bvi_context_lighting(context)->sky_vertex_array);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    return BV_SUCCESS;
}
